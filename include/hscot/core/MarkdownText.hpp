#pragma once
// Names from the user's input (cell, family, setting and method names) written into a Markdown file (report.md,
// active-queries.md). Written verbatim, a name like "<svg onload=alert(1)>" would be live HTML in a Markdown viewer,
// a '|' would split a table cell and a newline would end a table row; so every such name goes through markdownText.

#include <string>
#include <string_view>

namespace hscot {

/// `text` as literal inline Markdown (in a paragraph or a table cell, never at the start of a line):
///   - '&', '<' and '>' as the HTML entities &amp; &lt; &gt; (no raw HTML, no autolink);
///   - '|' (a table's column separator) and the characters that open inline markup (\ ` * _ [ ] ~ $) escaped with a
///     backslash;
///   - control bytes (a newline, a carriage return) shown as escapes as in messages (printableText: \n, \r, \xNN),
///     so the text stays on its line.
/// Other bytes, UTF-8 included, are kept as they are: a plain name ("gridworld-estop") is unchanged.
[[nodiscard]] std::string markdownText(std::string_view text);

/// `path` as the target of a Markdown link or image, "(figures/<path>)": every byte outside A-Z a-z 0-9 - . _ ~ /
/// percent-encoded (a space or a ')' would end the target).
[[nodiscard]] std::string markdownLinkTarget(std::string_view path);

}  // namespace hscot
