#pragma once
// The answering page (docs/queries.md "The answering page"): one self-contained HTML file, its template in
// src/queries/page/index.html embedded at build time, with queries.json inlined so that it works from file://.

#include <nlohmann/json.hpp>

#include <string>

namespace hscot {

/// The page for `queries` (queries.json's JSON): the template with the JSON in its data element, every '<' written as
/// \u003c so that no string in it can end the script element.
[[nodiscard]] std::string queryPageHtml(const nlohmann::ordered_json& queries);

}  // namespace hscot
