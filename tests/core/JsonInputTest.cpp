// Strict JSON input (core/JsonInput.hpp): duplicate and unknown keys, numbers beyond a double, positions of syntax
// errors, integers that would wrap.
#include "hscot/core/JsonInput.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

namespace hscot {
namespace {

std::string errorOf(std::string_view text) {
  try {
    static_cast<void>(parseJsonDocument(text, "f.json"));
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "";
}

TEST(JsonInputTest, ValidDocumentsParseAsNlohmannDoes) {
  const std::string text = R"({"a": [1, {"b": 2.5, "c": [true, null]}], "d": "x", "e": {"a": 1}})";
  EXPECT_EQ(parseJsonDocument(text, "f.json"), nlohmann::json::parse(text));
}

TEST(JsonInputTest, DuplicateKeysAreNamedByTheirPath) {
  EXPECT_EQ(errorOf(R"({"gamma": 0.9, "gamma": 0.5})"), "f.json: document: duplicate key \"gamma\"");
  EXPECT_EQ(errorOf(R"({"m": [{"a": 1}, {"b": [0, {"k": 1, "k": 2}]}]})"),
            "f.json: m[1].b[1]: duplicate key \"k\"");
  // The same key in different objects is not a duplicate.
  EXPECT_EQ(errorOf(R"({"x": {"a": 1}, "y": {"a": 1}, "a": [{"a": 1}, {"a": 2}]})"), "");
}

TEST(JsonInputTest, NumbersBeyondADoubleAreErrorsNamingTheFile) {
  const std::string message = errorOf(R"({"seed": 1, "w": [0.5, 1e999]})");
  EXPECT_NE(message.find("f.json: invalid JSON in w"), std::string::npos) << message;
  EXPECT_NE(message.find("1e999"), std::string::npos) << message;
  EXPECT_EQ(message.find("[json.exception"), std::string::npos) << message;
}

TEST(JsonInputTest, SyntaxErrorsNameLineAndColumn) {
  const std::string message = errorOf("{\n  \"a\": 1,\n  \"b\" 2\n}");
  EXPECT_NE(message.find("f.json: invalid JSON at line 3, column"), std::string::npos) << message;
  EXPECT_EQ(message.find("[json.exception"), std::string::npos) << message;
  EXPECT_NE(errorOf("").find("f.json: invalid JSON at line 1, column 1"), std::string::npos);
  // No source: the caller prefixes it.
  try {
    static_cast<void>(parseJsonDocument("[1,", ""));
    FAIL() << "no error";
  } catch (const std::invalid_argument& error) {
    EXPECT_EQ(std::string(error.what()).rfind("invalid JSON at line 1", 0), 0u) << error.what();
  }
}

TEST(JsonInputTest, UnknownKeysAreErrorsListingTheKnownOnes) {
  const nlohmann::json object = nlohmann::json::parse(R"({"format": 1, "terminal": [1]})");
  EXPECT_NO_THROW(requireKnownKeys(object, {"format", "terminal"}, "document"));
  try {
    requireKnownKeys(object, {"format", "terminals"}, "document");
    FAIL() << "no error";
  } catch (const std::invalid_argument& error) {
    EXPECT_STREQ(error.what(), "document: unknown key \"terminal\" (expected one of format, terminals)");
  }
}

TEST(JsonInputTest, IntegersAreCheckedBeforeTheyAreNarrowed) {
  const nlohmann::json doc = nlohmann::json::parse(R"([4294967297, 18446744073709551615, -3, 2.5, 7])");
  EXPECT_THROW(static_cast<void>(jsonInteger(doc[0], "a", 0, std::numeric_limits<int>::max())), std::invalid_argument);
  // Above INT64_MAX: nlohmann's get<std::int64_t>() would give −1.
  EXPECT_THROW(static_cast<void>(jsonInteger(doc[1], "a", std::numeric_limits<std::int64_t>::min(),
                                             std::numeric_limits<std::int64_t>::max())),
               std::invalid_argument);
  EXPECT_THROW(static_cast<void>(jsonInteger(doc[2], "a", 0, 10)), std::invalid_argument);
  EXPECT_THROW(static_cast<void>(jsonInteger(doc[3], "a", 0, 10)), std::invalid_argument);
  EXPECT_EQ(jsonInteger(doc[4], "a", 0, 10), 7);
}

}  // namespace
}  // namespace hscot
