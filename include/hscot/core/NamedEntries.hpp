#pragma once
// The lookups every registry shares (teachers, learners, LP backends): an entry is any struct with a `name`.

#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace hscot {

/// The entry called `name`, or nullptr.
template <typename Entry>
[[nodiscard]] const Entry* findNamed(std::span<const Entry> entries, std::string_view name) {
  for (const Entry& entry : entries)
    if (entry.name == name) return &entry;
  return nullptr;
}

/// "a, b, c": the entries' names, for error messages.
template <typename Entry>
[[nodiscard]] std::string joinNames(std::span<const Entry> entries) {
  std::string names;
  for (const Entry& entry : entries) names += (names.empty() ? "" : ", ") + std::string(entry.name);
  return names;
}

/// The entries made by each maker, in order (a registry's table of entry functions, evaluated once by the caller).
template <typename Entry, typename Makers>
[[nodiscard]] std::vector<Entry> makeEntries(const Makers& makers) {
  std::vector<Entry> out;
  out.reserve(makers.size());
  for (const auto make : makers) out.push_back(make());
  return out;
}

}  // namespace hscot
