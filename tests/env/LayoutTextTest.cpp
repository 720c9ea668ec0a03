// Layout text formats: ASCII and Minigrid pprint_grid, round trips and errors.
#include "hscot/env/LayoutText.hpp"
#include "hscot/env/MinigridLava.hpp"
#include "hscot/env/Registry.hpp"

#include <gtest/gtest.h>

namespace hscot {
namespace {

TEST(LayoutText, AsciiRoundTripOfEveryRegisteredFamily) {
  for (const RegistryEntry& entry : environmentRegistry()) {
    SCOPED_TRACE(entry.name);
    const EnvironmentFamily family = entry.make(1337);
    for (const GridLayout& layout : family.layouts) {
      const std::string text = toAsciiLayout(layout);
      EXPECT_EQ(parseAsciiLayout(text), layout);
    }
  }
}

TEST(LayoutText, AsciiAlphabet) {
  const GridLayout layout = parseAsciiLayout("#####\n#>L.#\n#0A9#\n#..G#\n#####\n");
  EXPECT_EQ(layout.width, 5);
  EXPECT_EQ(layout.height, 5);
  EXPECT_EQ(layout.at(0, 0), Cell::Wall);
  EXPECT_EQ(layout.at(2, 1), Cell::Lava);
  EXPECT_EQ(layout.at(3, 3), Cell::Goal);
  EXPECT_EQ(layout.at(2, 2), Cell::Goal);
  EXPECT_EQ(layout.colorAt(2, 2), 0);  // 'A' = terminal of colour 0
  EXPECT_EQ(layout.colorAt(3, 2), 9);
  EXPECT_EQ(layout.colorAt(1, 2), 0);
  EXPECT_EQ(layout.colorAt(3, 1), -1);
  ASSERT_TRUE(layout.agent.has_value());
  EXPECT_EQ(*layout.agent, (AgentPose{1, 1, 0}));
}

TEST(LayoutText, AsciiErrorsNameTheLineAndColumn) {
  try {
    (void)parseAsciiLayout("###\n#?#\n###\n");
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("line 2 column 2"), std::string::npos) << error.what();
  }
  EXPECT_THROW((void)parseAsciiLayout("###\n##\n"), std::invalid_argument);    // ragged
  EXPECT_THROW((void)parseAsciiLayout("\n\n"), std::invalid_argument);         // empty
  EXPECT_THROW((void)parseAsciiLayout("#>#\n#<#\n"), std::invalid_argument);  // two agents
}

TEST(LayoutText, ReadsMinigridPprintGrid) {
  // LavaGapS5 as Minigrid's pprint_grid prints it, gap at (2, 2).
  const std::string text =
      "WGWGWGWGWG\n"
      "WG>>VR  WG\n"
      "WG      WG\n"
      "WG  VRGGWG\n"
      "WGWGWGWGWG";
  const GridLayout layout = parseMinigridLayout(text);
  EXPECT_EQ(layout.width, 5);
  EXPECT_EQ(layout.height, 5);
  EXPECT_EQ(layout.at(2, 1), Cell::Lava);
  EXPECT_EQ(layout.at(2, 2), Cell::Floor);
  EXPECT_EQ(layout.at(3, 3), Cell::Goal);
  EXPECT_EQ(*layout.agent, (AgentPose{1, 1, 0}));
  EXPECT_EQ(toMinigridLayout(layout), text);
}

TEST(LayoutText, MinigridRoundTripOfGeneratedLayoutsAndAgentDirections) {
  Rng rng(3);
  for (int draw = 0; draw < 20; ++draw) {
    GridLayout layout = sampleLavaCrossingLayout(9, 2, rng);
    layout.agent->direction = draw % 4;  // VV is an agent facing down, not lava
    EXPECT_EQ(parseMinigridLayout(toMinigridLayout(layout)), layout);
  }
}

TEST(LayoutText, MinigridToleratesStrippedTrailingSpacesAndRejectsUnknownObjects) {
  const GridLayout layout = parseMinigridLayout("WGWGWG\nWG\nWGWGWG\n");
  EXPECT_EQ(layout.width, 3);
  EXPECT_EQ(layout.at(1, 1), Cell::Floor);
  EXPECT_EQ(layout.at(2, 1), Cell::Floor);
  try {
    (void)parseMinigridLayout("WGWG\nWGKY\n");
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("row 2 cell 2"), std::string::npos) << error.what();
  }
}

TEST(LayoutText, MinigridFormOfABlankLastRowReadsBack) {
  // A last row of plain floor would be a blank last line, which the reader drops as trailing whitespace; it is
  // written as floor tiles instead (found by the layout fuzzer: fuzz/regressions/LayoutTextFuzzer/).
  for (const char* ascii : {".\n", "##\n..\n", "#.G\n...\n"}) {
    SCOPED_TRACE(ascii);
    const GridLayout layout = parseAsciiLayout(ascii);
    EXPECT_EQ(parseMinigridLayout(toMinigridLayout(layout)), layout);
  }
}

}  // namespace
}  // namespace hscot

