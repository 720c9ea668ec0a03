#pragma once
// Strict reading of the JSON files a user writes (MDP files, family files): one place for the rules every JSON
// input follows, as the TOML reader follows them for configs.
//   - a syntax error names the source, the line and the column;
//   - a number outside double's range (1e999) is an error, not the JSON library's internal message;
//   - a key given twice in one object is an error (the JSON library would keep the last value silently);
//   - requireKnownKeys: a key the format does not define is an error, so a typo ("terminal") is not ignored.
// Every error is a std::invalid_argument whose message starts with the source.

#include <nlohmann/json.hpp>

#include <initializer_list>
#include <string_view>

namespace hscot {

/// Parses `text` as one JSON document under the rules above; `source` (a file name, "Mdp.from_json") starts every
/// error message (none when it is empty: the caller adds it).
[[nodiscard]] nlohmann::json parseJsonDocument(std::string_view text, std::string_view source);

/// Throws std::invalid_argument("<path>: unknown key \"k\" (expected one of a, b, ...)") unless every key of the
/// JSON object `object` is one of `known`. `path` names the object ("document", "members[2]").
void requireKnownKeys(const nlohmann::json& object, std::initializer_list<std::string_view> known,
                      std::string_view path);

/// The integer at `value` if it is a JSON integer within [lowest, highest]; otherwise std::invalid_argument naming
/// `path`. Unlike nlohmann's get<std::int64_t>(), an unsigned value above INT64_MAX is an error, not a wrap-around.
[[nodiscard]] std::int64_t jsonInteger(const nlohmann::json& value, std::string_view path, std::int64_t lowest,
                                       std::int64_t highest);

}  // namespace hscot
