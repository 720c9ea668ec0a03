#pragma once
// The answering page (docs/queries.md "The answering page"): one self-contained HTML file, its template in
// src/queries/page/index.html embedded at build time, with queries.json inlined so that it works from file://.

#include <nlohmann/json.hpp>

#include <string>

namespace hscot {

/// The page for `queries` (queries.json's JSON): the template with the JSON in its data element, every '<' written as
/// \u003c so that no string in it can end the script element.
[[nodiscard]] std::string queryPageHtml(const nlohmann::ordered_json& queries);
/// The same with a study descriptor in the element #hscot-study (the study server's page; study/StudyRequests.hpp):
/// the page then also sends every answer to the server. queryPageHtml(queries) writes null there.
[[nodiscard]] std::string queryPageHtml(const nlohmann::ordered_json& queries, const nlohmann::ordered_json& study);

}  // namespace hscot
