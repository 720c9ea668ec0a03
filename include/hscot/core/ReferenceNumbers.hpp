#pragma once
// The reference numbers hscot prints beside its own: the paper's published values and the numbers of runs of the
// authors' code. Their one source is data/reference/reference-numbers.json (each section cites where its numbers
// come from; docs/reference-behaviour.md §13 describes them); the build embeds the file, so no path is needed at
// run time.

#include <nlohmann/json.hpp>

#include <string>
#include <string_view>
#include <vector>

namespace hscot {

/// The whole file, parsed once.
[[nodiscard]] const nlohmann::json& referenceNumbers();

/// The entry at a JSON pointer (e.g. "/authors/layout_sweep"). Throws std::logic_error naming the pointer when the
/// embedded file lacks it.
[[nodiscard]] const nlohmann::json& referenceEntry(std::string_view pointer);

/// The value at a JSON pointer (e.g. "/authors/two_mdp/grid_area/0"). Throws std::logic_error naming the pointer
/// when the embedded file lacks it or it is not a number.
[[nodiscard]] double referenceNumber(std::string_view pointer);

/// The numbers of an array at a JSON pointer. Throws std::logic_error as above.
[[nodiscard]] std::vector<double> referenceNumbers(std::string_view pointer);

/// The paper's published value of a report cell ("≈0.3", "4.3 ± 0.4"), or "" when the paper has none.
[[nodiscard]] std::string publishedReportValue(std::string_view domain, std::string_view setting,
                                               std::string_view method, std::string_view metric);

}  // namespace hscot
