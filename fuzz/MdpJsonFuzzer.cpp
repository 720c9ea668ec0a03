// Fuzz target: the text of an MDP file (docs/mdp-json.md), read strictly (core/JsonInput.hpp) and validated by
// mdpDocumentFromText. A document that reads is written back with toJson and must read back to the same document.
// Bad input is std::invalid_argument; anything else that escapes (another exception, a crash, UB, a leak) is a finding.
#include "FuzzSupport.hpp"

#include "hscot/core/JsonInput.hpp"
#include "hscot/env/MdpJson.hpp"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

namespace {

constexpr std::string_view kTarget = "MdpJsonFuzzer";

bool sameVector(const hscot::Vector& a, const hscot::Vector& b) { return a.size() == b.size() && a == b; }

bool sameDocument(const hscot::MdpDocument& a, const hscot::MdpDocument& b) {
  if (!(a.mdp == b.mdp)) return false;
  if (a.trueReward.has_value() != b.trueReward.has_value()) return false;
  if (a.trueReward && !sameVector(*a.trueReward, *b.trueReward)) return false;
  return a.seed == b.seed && a.family == b.family && a.index == b.index && a.layout == b.layout;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::optional<hscot::MdpDocument> document;
  try {
    document.emplace(hscot::mdpDocumentFromText(hscot::fuzz::inputText(data, size), "fuzz"));
  } catch (const std::invalid_argument& error) {
    hscot::fuzz::rejected(error);
    return 0;
  }
  const std::string written = hscot::toJson(*document).dump();
  std::optional<hscot::MdpDocument> reread;
  try {
    reread.emplace(hscot::mdpDocumentFromJson(hscot::parseJsonDocument(written, "written")));
  } catch (const std::invalid_argument& error) {
    hscot::fuzz::finding(kTarget, std::string("the written document does not read back: ") + error.what());
  }
  if (!sameDocument(*document, *reread))
    hscot::fuzz::finding(kTarget, "the written document reads back different: " + written);
  return 0;
}
