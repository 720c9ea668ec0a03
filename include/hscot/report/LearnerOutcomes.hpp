#pragma once
// The report's "Learner outcomes" section: how often each method's learner ended in each status, how many max-margin
// fits could not be centred on their optimal face (learning/MaxMarginLearner.hpp "A unique ŵ"), how many had a unique
// optimum, and how many candidate atoms of a rational teacher w* violates (rounding noise taught as knowledge, if it
// were ever more than 0). Tallied from the result files as the report reads them.

#include <nlohmann/json.hpp>

#include <cstddef>
#include <map>
#include <string>

namespace hscot {

struct MethodOutcomes {
  std::size_t runs = 0;                         ///< learner runs (a uniform trial is one)
  std::map<std::string, std::size_t> statuses;  ///< learner.status → runs
  std::size_t centredEligible = 0;              ///< consistent max-margin runs asked for the face's centre
  std::size_t notCentred = 0;                   ///< of those, runs whose centre was not found (ŵ = the LP's vertex)
  std::size_t uniqueOptimum = 0;                ///< of those, runs whose optimal face is a point
  std::size_t degenerate = 0;                   ///< runs whose ŵ lies in the lineality space (learner.degenerate)
};

struct LearnerOutcomes {
  std::map<std::string, MethodOutcomes> methods;  ///< by method name
  std::size_t files = 0;
  std::size_t rationalAtoms = 0;         ///< candidate atoms of modalities answered by a rational teacher
  std::size_t rationalInconsistent = 0;  ///< of those, atoms with a row that w* violates
  /// E-stops of a rational teacher halted by the authors' saturating rule (feedback.estop.rule = "reference",
  /// docs/reference-behaviour.md §4.6), which chooses the halt by undiscounted returns: counted apart, since w* can
  /// violate their rows by design.
  std::size_t referenceRuleAtoms = 0;
  std::size_t referenceRuleInconsistent = 0;

  /// Adds one result file of `hscot run` (its parsed JSON).
  void add(const nlohmann::json& result);
  /// The Markdown section (a heading, a table and a line on the rational teachers' atoms).
  [[nodiscard]] std::string section() const;
};

}  // namespace hscot
