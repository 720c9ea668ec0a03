// Names of results folders (include/hscot/core/FolderName.hpp).

#include "hscot/core/FolderName.hpp"

#include "hscot/core/Error.hpp"

#include <fmt/format.h>

#include <string>

namespace hscot {
namespace {

/// The name as a message may show it: control bytes as \xNN, at most 60 bytes then "…".
std::string shown(std::string_view name) {
  std::string out;
  for (std::size_t i = 0; i < name.size() && i < 60; ++i) {
    const auto byte = static_cast<unsigned char>(name[i]);
    if (byte < 0x20 || byte == 0x7f) out += fmt::format("\\x{:02x}", byte);
    else out += name[i];
  }
  if (name.size() > 60) out += "…";
  return out;
}

}  // namespace

void requireFamilyName(std::string_view name, std::string_view where) {
  if (!isFolderName(name))
    throwInvalid("{}: name \"{}\" is not a valid family name (it names results folders: one path component of at "
                 "most {} printable characters, not \".\" or \"..\")",
                 where, shown(name), kMaxFolderNameLength);
}

}  // namespace hscot
