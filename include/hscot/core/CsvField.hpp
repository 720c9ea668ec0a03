#pragma once
// How every CSV file of hscot writes a text field (a cell, family or setting name), per RFC 4180: a field holding a
// ',', a '"', a CR or an LF is enclosed in double quotes, with each '"' doubled; any other field is written as it is
// (so plain names read the same as before, and csv.DictReader or any RFC 4180 reader gets the name back).

#include <string>
#include <string_view>

namespace hscot {

/// `text` enclosed in double quotes, each '"' doubled: always a quoted field (for the columns that were always quoted).
[[nodiscard]] inline std::string quotedCsvField(std::string_view text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + '"';
}

/// `text` as one CSV field: quoted (quotedCsvField) when it holds ',', '"', CR or LF, else as it is.
[[nodiscard]] inline std::string csvField(std::string_view text) {
  return text.find_first_of(",\"\r\n") == std::string_view::npos ? std::string(text) : quotedCsvField(text);
}

}  // namespace hscot
