#pragma once
// The learners by name: what `learner.objective` names in a config and what the cell runner calls for every teacher
// alike.
//
// A learner maps the rows of a teaching set D (n × d, row v meaning w·v ≥ 0) to ŵ and a LearnerResult. Its entry
// says which rows it sees and which [learner] keys apply to it:
//   irredundantRows  it sees D's rows deduplicated and then cut to their non-redundant subset (the authors' objectives,
//                    as their code does: the mean margin depends on which rows are present); otherwise only
//                    deduplicated (the max-margin optimum does not depend on duplicates)
//   keys             the [learner] keys besides "objective" it reads (a config that sets another is still valid: the
//                    key is recorded, and documented as ignored by this learner)
// Adding a learner is its own files (learning/<Name>.hpp/.cpp, defining its entry) plus one line in kLearners
// (src/learning/LearnerRegistry.cpp).

#include "hscot/core/Types.hpp"
#include "hscot/learning/MaxMarginLearner.hpp"
#include "hscot/lp/LpSolver.hpp"

#include <span>
#include <string>
#include <string_view>

namespace hscot {

struct LearnerEntry {
  std::string_view name;         ///< e.g. "max-margin"
  std::string_view description;  ///< one line
  bool irredundantRows = false;
  std::span<const std::string_view> keys;
  LearnerResult (*learn)(const Matrix& rows, LpSolver& solver, const LearnerOptions& options) = nullptr;
};

/// Every learner, the default ("max-margin") first.
[[nodiscard]] std::span<const LearnerEntry> learnerRegistry();

/// The learner called `name`, or nullptr.
[[nodiscard]] const LearnerEntry* findLearner(std::string_view name);

/// The learner called `name`. Throws std::invalid_argument naming it and the known ones.
[[nodiscard]] const LearnerEntry& learnerNamed(std::string_view name);

/// "max-margin, ...": the names, for error messages.
[[nodiscard]] std::string learnerNames();

}  // namespace hscot
