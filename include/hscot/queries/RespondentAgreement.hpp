#pragma once
// Several respondents answering the same queries (docs/queries.md "Many respondents"): how much they agree
// (Krippendorff's α for nominal data) and the majority answer per query.
//
// Answers are compared as categories: two answers are the same category when their canonical JSON (answerJson
// without "id" and "seconds", keys sorted) is the same string. An abstention (an answer without content) is no
// category: it is left out of α and of the majority.

#include "hscot/queries/Query.hpp"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace hscot {

/// The category of an answer: its canonical JSON, without the query id and the time taken.
[[nodiscard]] std::string answerCategory(const QueryAnswer& answer);

/// Whether the answer abstains (a skip: "can't tell"), so there is no answer to compare.
[[nodiscard]] bool isAbstention(const QueryAnswer& answer);

/// Krippendorff's α (nominal) over units (questions), each the categories its coders (respondents) gave.
struct NominalAlpha {
  std::optional<double> alpha;  ///< unset when undefined (`undefined` says why)
  std::string undefined;
  std::size_t units = 0;            ///< units with at least 2 values (pairable)
  std::size_t pairableValues = 0;   ///< n: the values in those units
  double observedDisagreement = 0.0;  ///< D_o
  double expectedDisagreement = 0.0;  ///< D_e
};

/// α of `units` (each unit: the values its coders gave, one per coder who gave one; units with fewer than 2 values
/// are not pairable and left out). Undefined with fewer than 2 pairable units, or when every pairable value is the
/// same category (no variation: D_e = 0).
[[nodiscard]] NominalAlpha krippendorffAlphaNominal(const std::vector<std::vector<std::string>>& units);

/// The majority answers of several respondents' answers: one per query answered by somebody, in `queryOrder`.
struct MajorityTie {
  std::string id;                        ///< the query
  std::vector<std::string> tied;         ///< the tied categories, in the order of their first respondent
  std::size_t chosenRespondent = 0;      ///< the position of the respondent whose answer was taken
};
struct MajorityAnswers {
  std::vector<QueryAnswer> answers;  ///< the chosen answers (without `seconds`), in query order
  std::vector<std::size_t> votes;    ///< per chosen answer: the respondents who gave it
  std::vector<std::size_t> given;    ///< per chosen answer: the respondents who answered the query
  std::vector<MajorityTie> ties;
};

/// Per query the most common category among the respondents' answers (abstentions left out); a tie goes to the
/// category of the first respondent (in `sheets` order) who gave one of the tied ones. `queryOrder`: the query ids
/// in the order the result lists them.
[[nodiscard]] MajorityAnswers majorityAnswers(const std::vector<std::vector<QueryAnswer>>& sheets,
                                              const std::vector<std::string>& queryOrder);

}  // namespace hscot
