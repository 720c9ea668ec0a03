#pragma once
// Names that become folders of a results tree (a cell's name, a family's name): one path component, printable, short.

#include <cstddef>
#include <string_view>

namespace hscot {

/// The longest name accepted for a results folder (file systems allow 255 bytes; the rest is left for suffixes).
inline constexpr std::size_t kMaxFolderNameLength = 200;

/// Whether `name` is one path component of at most kMaxFolderNameLength printable bytes: not empty, no '/' or '\',
/// not "." or "..", no control character (a NUL would cut the path short and leave a stray folder).
[[nodiscard]] inline bool isFolderName(std::string_view name) {
  if (name.empty() || name.size() > kMaxFolderNameLength || name == "." || name == "..") return false;
  for (const char c : name) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 0x20 || byte == 0x7f || c == '/' || c == '\\') return false;
  }
  return true;
}

/// Throws std::invalid_argument "<where>: name "…" is not a valid family name (…)" unless isFolderName(name): the rule
/// of a config's environment.name, for names given any other way (Python). The name is shown escaped (a NUL or a
/// newline would cut or split the message).
void requireFamilyName(std::string_view name, std::string_view where);

}  // namespace hscot
