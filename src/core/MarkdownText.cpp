#include "hscot/core/MarkdownText.hpp"

#include "hscot/core/PrintableText.hpp"

#include <fmt/format.h>

namespace hscot {

std::string markdownText(std::string_view text) {
  const std::string printable = printableText(text);  // control bytes first: their escapes' '\' is escaped below
  std::string out;
  out.reserve(printable.size());
  for (const char c : printable) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '|': case '\\': case '`': case '*': case '_': case '[': case ']': case '~': case '$':
        out += '\\';
        out += c;
        break;
      default: out += c;
    }
  }
  return out;
}

std::string markdownLinkTarget(std::string_view path) {
  std::string out;
  for (const char c : path) {
    const bool kept = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' ||
                      c == '.' || c == '_' || c == '~' || c == '/';
    if (kept) out += c;
    else out += fmt::format("%{:02X}", static_cast<unsigned char>(c));
  }
  return out;
}

}  // namespace hscot
