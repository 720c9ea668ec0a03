// Fuzz target: layout texts (docs/layout-format.md), ASCII and Minigrid's pprint_grid. The text goes through
// mdpFromLayoutText (format and rules detected), and through parseAsciiLayout and parseMinigridLayout directly; a
// layout that parses is written in each form it has (toAsciiLayout, toMinigridLayout) and must read back the same.
// Bad input is std::invalid_argument; anything else that escapes (another exception, a crash, UB, a leak) is a finding.
#include "FuzzSupport.hpp"

#include "hscot/env/LayoutMdp.hpp"
#include "hscot/env/LayoutText.hpp"

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace {

constexpr std::string_view kTarget = "LayoutTextFuzzer";

template <class Parse>
void requireReadsBack(const hscot::GridLayout& layout, const std::string& text, Parse parse, std::string_view form) {
  hscot::GridLayout reread;
  try {
    reread = parse(text);
  } catch (const std::invalid_argument& error) {
    hscot::fuzz::finding(kTarget, std::string(form) + " form does not read back: " + error.what() + "\n" + text);
  }
  if (!(reread == layout)) hscot::fuzz::finding(kTarget, std::string(form) + " form reads back different:\n" + text);
}

/// Writes the layout in every form that can hold it and reads each back.
void checkRoundTrips(const hscot::GridLayout& layout) {
  if (hscot::hasAsciiForm(layout))
    requireReadsBack(layout, hscot::toAsciiLayout(layout), hscot::parseAsciiLayout, "ASCII");
  // pprint_grid has no colours, and it draws an agent instead of its cell, which reads back as floor.
  const bool agentOnFloor = !layout.agent || layout.at(layout.agent->x, layout.agent->y) == hscot::Cell::Floor;
  if (layout.colors.empty() && agentOnFloor)
    requireReadsBack(layout, hscot::toMinigridLayout(layout), hscot::parseMinigridLayout, "Minigrid");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = hscot::fuzz::inputText(data, size);
  try {
    static_cast<void>(hscot::mdpFromLayoutText(text, hscot::LayoutMdpOptions{}));
  } catch (const std::invalid_argument& error) {
    hscot::fuzz::rejected(error);
  }
  for (const auto parse : {hscot::parseAsciiLayout, hscot::parseMinigridLayout}) {
    hscot::GridLayout layout;
    try {
      layout = parse(text);
    } catch (const std::invalid_argument& error) {
      hscot::fuzz::rejected(error);
      continue;
    }
    checkRoundTrips(layout);
  }
  return 0;
}
