#pragma once
// The teachers by name: what `teaching.methods` lists in a config, what the cell runner runs, the order of the report's
// tables, what Python's `teacher_names()` returns.
//
// A teacher maps the cell's candidates and universe to a teaching set D. Its entry says how to run it:
//   repeated   it is a random baseline: it runs `teaching.uniform_trials` times, trial t with its own stream, and the
//              result file keeps every trial ("trials" instead of "result")
//   sizedBy    it draws as many atoms as that teacher chose (the uniform baseline: "hscot"), which then runs first
//   oracle     it is an upper baseline that consults the held-out regret of candidate teaching sets
//              (TeacherInput::heldOutRegret), e.g. the best single environment
//   universeLps  it solves about as many LPs as building U once more (implication checks, per-environment
//              universes): what a run's cost estimate counts for it (config/CostEstimate.hpp)
//   teach      the teacher itself; `facts` are its own result fields, written into its run's JSON (after
//              "uncovered_elements"), e.g. SCOT's environment
//   options    its table: the [teaching] options besides "methods" it reads (teaching/TeacherOptions.hpp,
//              core/OptionTable.hpp), each declared once, with its bounds and doc
// Entries are written with designated initialisers (.name = ..., .teach = ...), so a field added here never shifts
// another. Adding a teacher is its own files (teaching/<Name>.hpp/.cpp, defining its entry) plus one line in kTeachers
// (src/teaching/TeacherRegistry.cpp); docs/development.md walks through an example.

#include "hscot/constraints/Universe.hpp"
#include "hscot/feedback/CandidateGenerator.hpp"
#include "hscot/lp/LpSolver.hpp"
#include "hscot/teaching/TeacherOptions.hpp"
#include "hscot/teaching/TeachingSet.hpp"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <string_view>

namespace hscot {

/// The mean held-out regret of the reward learned from a teaching set, as the cell would learn and evaluate it: what
/// an oracle baseline may consult (it sees the held-out environments; a real teacher does not).
using HeldOutRegretOracle = std::function<double(const TeachingSet& teaching, LpSolver& solver)>;

/// What a teacher sees.
struct TeacherInput {
  const CandidateAtoms& candidates;
  const ConstraintUniverse& universe;
  LpSolver& solver;
  std::uint64_t seed = 0;       ///< the cell's root seed: a teacher's streams are children of Rng(seed)
  std::size_t trial = 0;        ///< repeated teachers: the trial, 0 ≤ trial < uniform_trials
  std::size_t atomCount = 0;    ///< teachers with sizedBy: |D| of that teacher
  const HeldOutRegretOracle* heldOutRegret = nullptr;  ///< set for teachers with `oracle`
  /// The [teaching] options, coverMultiplicity already chosen (a cell takes it from expectedMistakeRate when set).
  TeacherOptions options{};
};

struct TeacherOutput {
  TeachingSet teaching;
  nlohmann::ordered_json facts = nlohmann::ordered_json::object();  ///< teacher-specific result fields
  std::size_t lpsSolved = 0;  ///< LPs the teacher itself solved
};

struct TeacherEntry {
  std::string_view name{};         ///< in configs and result files, e.g. "hscot"
  std::string_view label{};        ///< in reports and figures, e.g. "HSCOT"
  std::string_view description{};  ///< one line, for docs and error messages
  bool repeated = false;
  std::string_view sizedBy{};      ///< empty: none
  bool oracle = false;             ///< it consults TeacherInput::heldOutRegret (a baseline, not a teacher)
  bool universeLps = false;        ///< it solves about as many LPs as building U (the cost estimate counts them)
  std::span<const TeacherOption> options{};
  TeacherOutput (*teach)(const TeacherInput& input) = nullptr;
};

/// Every teacher, in the order of reports.
[[nodiscard]] std::span<const TeacherEntry> teacherRegistry();

/// The teacher called `name`, or nullptr.
[[nodiscard]] const TeacherEntry* findTeacher(std::string_view name);

/// The teacher called `name`. Throws std::invalid_argument naming it and the known ones.
[[nodiscard]] const TeacherEntry& teacherNamed(std::string_view name);

/// "hscot, hscot-implication, ...": the names, for error messages.
[[nodiscard]] std::string teacherNames();

/// The teacher's place in teacherRegistry() (unknown names after every known one).
[[nodiscard]] std::size_t teacherRank(std::string_view name);

/// Every teacher's options, each once, with the teachers that read it, in registry order: the [teaching] table's keys
/// besides "methods", in the order of its echo (cellTablesJson) and its docs. Throws std::logic_error, the first time,
/// when two teachers declare one name differently.
[[nodiscard]] const OptionList<TeacherOptions>& teacherOptions();

}  // namespace hscot
