// Option tables (core/OptionTable.hpp): the union of owners' tables, the checks of a given value, the echo rule and
// the Markdown table, on an options struct of the test's own.
#include "hscot/core/OptionTable.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace hscot {
namespace {

struct Knobs {
  bool flag = false;
  int count = 3;
  double rate = 0.25;
  std::optional<double> limit;
  double added = 1.0;
};

using Knob = OptionSpec<Knobs>;

constexpr std::array<Knob, 3> kFirst{{
    {.name = "flag", .field = &Knobs::flag, .doc = "a switch", .echo = OptionEcho::Always},
    {.name = "count",
     .field = &Knobs::count,
     .doc = "how many",
     .min = inclusive(1.0),
     .max = inclusive(10.0),
     .echo = OptionEcho::Always},
    {.name = "rate",
     .field = &Knobs::rate,
     .doc = "a share |x|",
     .min = inclusive(0.0),
     .max = exclusive(0.5),
     .note = "less than half",
     .echo = OptionEcho::Always},
}};

constexpr std::array<Knob, 3> kSecond{{
    {.name = "rate",
     .field = &Knobs::rate,
     .doc = "a share |x|",
     .min = inclusive(0.0),
     .max = exclusive(0.5),
     .note = "less than half",
     .echo = OptionEcho::Always},
    {.name = "limit", .field = &Knobs::limit, .doc = "a cap", .min = exclusive(0.0), .echo = OptionEcho::Always},
    {.name = "added", .field = &Knobs::added, .doc = "new", .min = exclusive(0.0), .keyword = false},
}};

OptionList<Knobs> knobs() {
  const std::array<OptionOwner<Knobs>, 2> owners{{{"first", kFirst}, {"second", kSecond}}};
  return collectOptions<Knobs>(owners);
}

std::string problemOf(const OptionList<Knobs>& list, std::string_view name, const OptionValue& value) {
  Knobs target;
  return assignOption(findOption(list, name)->spec, value, target);
}

TEST(OptionTable, TheUnionHasEachOptionOnceInTheOrderOfFirstDeclaration) {
  const OptionList<Knobs> list = knobs();
  std::vector<std::string_view> names;
  for (const DeclaredOption<Knobs>& option : list) names.push_back(option.spec.name);
  EXPECT_EQ(names, (std::vector<std::string_view>{"flag", "count", "rate", "limit", "added"}));
  EXPECT_EQ(findOption(list, "rate")->owners, (std::vector<std::string_view>{"first", "second"}));
  EXPECT_EQ(findOption(list, "limit")->owners, (std::vector<std::string_view>{"second"}));
  EXPECT_EQ(findOption(list, "none"), nullptr);
}

TEST(OptionTable, TwoOwnersMustDeclareANameAlike) {
  // The same name with another bound: a logic error naming both owners.
  static constexpr std::array<Knob, 1> kOther{{
      {.name = "rate", .field = &Knobs::rate, .doc = "a share |x|", .min = inclusive(0.0), .max = inclusive(0.5),
       .note = "less than half", .echo = OptionEcho::Always},
  }};
  const std::array<OptionOwner<Knobs>, 2> owners{{{"first", kFirst}, {"other", kOther}}};
  try {
    (void)collectOptions<Knobs>(owners);
    ADD_FAILURE() << "two specs of one name were accepted";
  } catch (const std::logic_error& error) {
    EXPECT_STREQ(error.what(), "option \"rate\" of other differs from that of first");
  }
  // The same name twice in one table.
  static constexpr std::array<Knob, 2> kTwice{{kFirst[0], kFirst[0]}};
  const std::array<OptionOwner<Knobs>, 1> twice{{{"twice", kTwice}}};
  EXPECT_THROW((void)collectOptions<Knobs>(twice), std::logic_error);
}

TEST(OptionTable, ValuesAreCheckedForTypeAndInterval) {
  const OptionList<Knobs> list = knobs();
  EXPECT_EQ(problemOf(list, "flag", OptionValue(std::int64_t{1})), "expected true or false, got an integer");
  EXPECT_EQ(problemOf(list, "count", OptionValue(2.0)), "expected an integer, got a floating-point number");
  EXPECT_EQ(problemOf(list, "count", OptionValue(true)), "expected an integer, got a boolean");
  EXPECT_EQ(problemOf(list, "count", OptionValue(std::int64_t{0})), "0 is out of range [1, 10]");
  EXPECT_EQ(problemOf(list, "count", OptionValue(std::int64_t{11})), "11 is out of range [1, 10]");
  EXPECT_EQ(problemOf(list, "rate", OptionValue(0.5)), "0.5 is not in [0, 0.5) (less than half)");
  EXPECT_EQ(problemOf(list, "rate", OptionValue(-0.0001)), "-0.0001 is not in [0, 0.5) (less than half)");
  EXPECT_EQ(problemOf(list, "rate", OptionValue(std::nan(""))), "expected a number, got nan");
  EXPECT_EQ(problemOf(list, "rate", OptionValue(std::monostate{})), "expected a number, got no value");
  EXPECT_EQ(problemOf(list, "limit", OptionValue(0.0)), "0 is not in (0, inf)");
  EXPECT_EQ(problemOf(list, "limit", OptionValue(std::numeric_limits<double>::infinity())), "");

  // The ends of the interval; an integer is a number; unset is a value only of an optional.
  Knobs target;
  EXPECT_EQ(assignOption(findOption(list, "rate")->spec, OptionValue(0.0), target), "");
  EXPECT_EQ(assignOption(findOption(list, "count")->spec, OptionValue(std::int64_t{10}), target), "");
  EXPECT_EQ(target.count, 10);
  EXPECT_EQ(assignOption(findOption(list, "limit")->spec, OptionValue(std::int64_t{2}), target), "");
  EXPECT_EQ(target.limit, 2.0);
  EXPECT_EQ(assignOption(findOption(list, "limit")->spec, OptionValue(std::monostate{}), target), "");
  EXPECT_FALSE(target.limit.has_value());
  EXPECT_EQ(assignOption(findOption(list, "flag")->spec, OptionValue(true), target), "");
  EXPECT_TRUE(target.flag);
  // A rejected value leaves the target as it was (rate 0, set above).
  EXPECT_NE(assignOption(findOption(list, "rate")->spec, OptionValue(0.9), target), "");
  EXPECT_EQ(target.rate, 0.0);
}

TEST(OptionTable, RangesAreWrittenWithTheirOpenAndClosedEnds) {
  const OptionList<Knobs> list = knobs();
  EXPECT_EQ(optionRange(findOption(list, "flag")->spec.info()), "");
  EXPECT_EQ(optionRange(findOption(list, "count")->spec.info()), "[1, 10]");
  EXPECT_EQ(optionRange(findOption(list, "rate")->spec.info()), "[0, 0.5)");
  EXPECT_EQ(optionRange(findOption(list, "limit")->spec.info()), "(0, inf)");
  EXPECT_EQ(formatOptionValue(OptionValue(1e-6)), "1e-06");
  EXPECT_EQ(formatOptionValue(OptionValue(std::monostate{})), "unset");
}

TEST(OptionTable, TheEchoHasEveryAlwaysOptionAndTheOthersOnlyWhenSet) {
  const OptionList<Knobs> list = knobs();
  Knobs values;
  nlohmann::ordered_json echo;
  echoOptions(optionStates(list, values), echo);
  EXPECT_EQ(echo.dump(), R"({"flag":false,"count":3,"rate":0.25,"limit":null})");

  values.added = 2.5;  // a WhenSet option away from its default
  values.limit = 4.0;
  nlohmann::ordered_json set;
  echoOptions(optionStates(list, values), set);
  EXPECT_EQ(set.dump(), R"({"flag":false,"count":3,"rate":0.25,"limit":4.0,"added":2.5})");

  values.added = 1.0;  // back at the default: absent again
  nlohmann::ordered_json back;
  echoOptions(optionStates(list, values), back);
  EXPECT_FALSE(back.contains("added"));
}

TEST(OptionTable, TheMarkdownTableHasOneRowPerOption) {
  const std::string table = optionsMarkdown("knobs", optionStates(knobs(), Knobs{}));
  EXPECT_EQ(table,
            "| key | default | range | read by | meaning |\n"
            "|---|---|---|---|---|\n"
            "| `knobs.flag` | `false` | – | `first` | a switch |\n"
            "| `knobs.count` | `3` | [1, 10] | `first` | how many |\n"
            "| `knobs.rate` | `0.25` | [0, 0.5) | `first`, `second` | a share \\|x\\| |\n"
            "| `knobs.limit` | unset | (0, inf) | `second` | a cap |\n"
            "| `knobs.added` | `1` | (0, inf) | `second` | new |\n");
  EXPECT_EQ(unknownKeywordMessage("call", "rat", optionStates(knobs(), Knobs{})),
            "call: unknown keyword 'rat' (known: flag, count, rate, limit)");
}

}  // namespace
}  // namespace hscot
