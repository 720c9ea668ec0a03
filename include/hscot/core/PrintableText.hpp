#pragma once
// Text from the user's input (file names, keys, cell names) echoed in a message: control characters would break the
// message's one line or the terminal, so they are shown as escapes.

#include <fmt/format.h>

#include <string>
#include <string_view>

namespace hscot {

/// `text` with every control byte (below 0x20, and 0x7f) as \n, \r, \t or \xNN; other bytes, UTF-8 included, as is.
[[nodiscard]] inline std::string printableText(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte >= 0x20 && byte != 0x7f) out += c;
    else if (c == '\n') out += "\\n";
    else if (c == '\r') out += "\\r";
    else if (c == '\t') out += "\\t";
    else out += fmt::format("\\x{:02x}", byte);
  }
  return out;
}

}  // namespace hscot
