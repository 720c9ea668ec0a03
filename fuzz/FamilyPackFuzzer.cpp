// Fuzz target: the text of a family file (docs/mdp-json.md, "Family files"), read strictly with parseJsonDocument
// (core/JsonInput.hpp), then validated by familyPackFromJson. Bad input is std::invalid_argument; anything else that
// escapes (another exception, a crash, UB, a leak) is a finding.
#include "FuzzSupport.hpp"

#include "hscot/core/JsonInput.hpp"
#include "hscot/env/FamilyPack.hpp"

#include <cstddef>
#include <cstdint>
#include <stdexcept>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const nlohmann::json json = hscot::parseJsonDocument(hscot::fuzz::inputText(data, size), "fuzz");
    static_cast<void>(hscot::familyPackFromJson(json));
  } catch (const std::invalid_argument& error) {
    hscot::fuzz::rejected(error);
  }
  return 0;
}
