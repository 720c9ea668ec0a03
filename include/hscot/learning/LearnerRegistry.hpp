#pragma once
// The learners by name: what `learner.objective` names in a config and what the cell runner calls for every teacher
// alike.
//
// A learner maps the rows of a teaching set D (n × d, row v meaning w·v ≥ 0) to ŵ and a LearnerResult. Its entry
// says which rows it sees and which [learner] keys apply to it:
//   irredundantRows  it sees D's rows deduplicated and then cut to their non-redundant subset (the authors' objectives,
//                    as their code does: the mean margin depends on which rows are present); otherwise only
//                    deduplicated (the max-margin optimum does not depend on duplicates)
//   atomRows         it sees every row of every atom as the teacher gave it (not normalised, not deduplicated: a
//                    likelihood counts a repeated answer twice and reads return gaps), with each row's source
//                    (LearnerInput::sources); irredundantRows is then ignored
//   options          its table: the [learner] options besides "objective" it reads (core/OptionTable.hpp), each
//                    declared once, with its bounds and doc. A config may set any learner's option (it is recorded,
//                    and documented as read by the learners that declare it).
// Entries are written with designated initialisers (.name = ..., .learn = ...), so a field added here never shifts
// another. Adding a learner is its own files (learning/<Name>.hpp/.cpp, defining its entry and its table) plus one
// line in kLearners and one in kOptionOrder (src/learning/LearnerRegistry.cpp).

#include "hscot/core/OptionTable.hpp"
#include "hscot/core/Types.hpp"
#include "hscot/feedback/Modality.hpp"
#include "hscot/learning/MaxMarginLearner.hpp"
#include "hscot/lp/LpSolver.hpp"

#include <cstdint>
#include <span>
#include <string>
#include <string_view>

namespace hscot {

/// Where a row of D came from: its atom (0-based, in D's order) and the atom's modality.
struct LearnerRowSource {
  std::size_t atom = 0;
  Modality modality = Modality::Demonstration;
  bool operator==(const LearnerRowSource&) const = default;
};

/// What a learner is given.
struct LearnerInput {
  const Matrix& rows;                          ///< n × d, row v meaning w·v ≥ 0
  std::span<const LearnerRowSource> sources;   ///< n entries for an atomRows learner, else empty
  std::uint64_t seed = 0;                      ///< the root of a stochastic learner's streams
  unsigned threads = 1;                        ///< a learner may use this many; its result must not depend on it
};

/// An option of the [learner] table (LearnerOptions holds its value).
using LearnerOption = OptionSpec<LearnerOptions>;

struct LearnerEntry {
  std::string_view name{};         ///< e.g. "max-margin"
  std::string_view description{};  ///< one line
  bool irredundantRows = false;
  bool atomRows = false;
  std::span<const LearnerOption> options{};
  LearnerResult (*learn)(const LearnerInput& input, LpSolver& solver, const LearnerOptions& options) = nullptr;
};

/// Every learner, the default ("max-margin") first.
[[nodiscard]] std::span<const LearnerEntry> learnerRegistry();

/// The learner called `name`, or nullptr.
[[nodiscard]] const LearnerEntry* findLearner(std::string_view name);

/// The learner called `name`. Throws std::invalid_argument naming it and the known ones.
[[nodiscard]] const LearnerEntry& learnerNamed(std::string_view name);

/// "max-margin, ...": the names, for error messages.
[[nodiscard]] std::string learnerNames();

/// Every learner's options, each once, with the learners that read it: the [learner] table's keys besides
/// "objective", in the order of its echo (cellTablesJson) and its docs. Throws std::logic_error, the first time, when
/// two learners declare one name differently.
[[nodiscard]] const OptionList<LearnerOptions>& learnerOptions();

}  // namespace hscot
