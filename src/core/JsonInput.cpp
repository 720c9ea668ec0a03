#include "hscot/core/JsonInput.hpp"

#include "hscot/core/Error.hpp"

#include <fmt/format.h>

#include <limits>
#include <set>
#include <string>
#include <vector>

namespace hscot {
namespace {

/// One open object or array while parsing: where the parser is, so that a duplicate key can be named by its path.
struct OpenContainer {
  bool isArray = false;
  std::size_t elements = 0;   ///< arrays: elements completed so far (the index of the next one)
  std::string key;            ///< objects: the key of the member being parsed
  std::set<std::string> keys; ///< objects: the keys seen so far
};

/// "transitions[3][1]", "members[0].labels": the path of the innermost open container, or (value = true) of the
/// value being parsed inside it. Each open container contributes the key or index of its member being parsed.
std::string pathOf(const std::vector<OpenContainer>& open, bool value = false) {
  std::string path;
  for (std::size_t i = 0; i + (value ? 0 : 1) < open.size(); ++i) {
    const OpenContainer& container = open[i];
    if (container.isArray) path += fmt::format("[{}]", container.elements);
    else if (i > 0) path += (path.empty() ? "" : ".") + container.key;  // open[0] is the document itself
  }
  return path.empty() ? std::string("document") : path;
}

/// "line L, column C" of the byte offset `byte` (1-based, as editors count).
std::string positionOf(std::string_view text, std::size_t byte) {
  std::size_t line = 1;
  std::size_t column = 1;
  for (std::size_t i = 0; i < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return fmt::format("line {}, column {}", line, column);
}

/// nlohmann's message without its "[json.exception.parse_error.101] parse error at line 1, column 2: " prefix.
std::string reasonOf(const std::string& what) {
  std::string_view reason = what;
  if (const std::size_t bracket = reason.find("] "); reason.starts_with("[json.exception.") && bracket != reason.npos)
    reason.remove_prefix(bracket + 2);
  if (const std::size_t colon = reason.find(": "); reason.starts_with("parse error") && colon != reason.npos)
    reason.remove_prefix(colon + 2);
  return std::string(reason);
}

/// "source: ", or nothing when the caller adds the source itself.
std::string prefixOf(std::string_view source) { return source.empty() ? std::string() : fmt::format("{}: ", source); }

}  // namespace

nlohmann::json parseJsonDocument(std::string_view text, std::string_view source) {
  std::vector<OpenContainer> open;
  open.emplace_back();  // the document itself: a parent that is neither, for pathOf
  const auto completed = [&] {
    if (open.back().isArray) ++open.back().elements;
  };
  const nlohmann::json::parser_callback_t track = [&](int, nlohmann::json::parse_event_t event,
                                                      nlohmann::json& parsed) {
    using Event = nlohmann::json::parse_event_t;
    switch (event) {
      case Event::object_start: open.push_back({}); break;
      case Event::array_start: open.push_back({true, 0, {}, {}}); break;
      case Event::key: {
        OpenContainer& object = open.back();
        object.key = parsed.get<std::string>();
        if (!object.keys.insert(object.key).second)
          throwInvalid("{}{}: duplicate key \"{}\"", prefixOf(source), pathOf(open), object.key);
        break;
      }
      case Event::object_end:
      case Event::array_end:
        open.pop_back();
        completed();
        break;
      case Event::value: completed(); break;
    }
    return true;
  };
  try {
    return nlohmann::json::parse(text.begin(), text.end(), track);
  } catch (const nlohmann::json::parse_error& error) {
    throwInvalid("{}invalid JSON at {}: {}", prefixOf(source), positionOf(text, error.byte == 0 ? 0 : error.byte - 1),
                 reasonOf(error.what()));
  } catch (const nlohmann::json::out_of_range& error) {  // 406: a number outside double's range
    throwInvalid("{}invalid JSON in {}: {} (numbers must fit a double, |x| < 1.8e308)", prefixOf(source),
                 pathOf(open, /*value=*/true), reasonOf(error.what()));
  } catch (const nlohmann::json::exception& error) {
    throwInvalid("{}invalid JSON in {}: {}", prefixOf(source), pathOf(open), reasonOf(error.what()));
  }
}

void requireKnownKeys(const nlohmann::json& object, std::initializer_list<std::string_view> known,
                      std::string_view path) {
  if (!object.is_object()) return;
  for (const auto& [key, value] : object.items()) {
    bool found = false;
    for (const std::string_view name : known) found = found || key == name;
    if (found) continue;
    std::string expected;
    for (const std::string_view name : known) expected += (expected.empty() ? "" : ", ") + std::string(name);
    throwInvalid("{}: unknown key \"{}\" (expected one of {})", path, key, expected);
  }
}

std::int64_t jsonInteger(const nlohmann::json& value, std::string_view path, std::int64_t lowest,
                         std::int64_t highest) {
  if (!value.is_number_integer()) throwInvalid("{}: expected an integer, got {}", path, value.type_name());
  if (value.is_number_unsigned() &&
      value.get<std::uint64_t>() > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()))
    throwInvalid("{}: {} is out of range [{}, {}]", path, value.get<std::uint64_t>(), lowest, highest);
  const std::int64_t v = value.get<std::int64_t>();
  if (v < lowest || v > highest) throwInvalid("{}: {} is out of range [{}, {}]", path, v, lowest, highest);
  return v;
}

}  // namespace hscot
