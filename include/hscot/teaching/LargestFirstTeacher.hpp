#pragma once
// Largest-first teaching: HSCOT with its greedy environment cover replaced by the plainest rule, a baseline for how
// much the greedy stage 1 matters.
//
//   Stage 1: the training environments in decreasing |U_k| (ties to the lowest index), each kept when it adds an
//            element of U not yet covered, until U is covered (or the environments run out).
//   Stage 2: HSCOT's atom cover within the kept environments, in that order (teaching/Hscot.hpp coverByAtomsOf).
// Deterministic; no LP. Its result facts: "largest_first_environments", how many environments stage 1 kept.
//
// Registered as "largest-first" (teaching/TeacherRegistry.hpp); docs/development.md uses it as the worked example
// of adding a teacher.

#include "hscot/constraints/Universe.hpp"
#include "hscot/feedback/CandidateGenerator.hpp"
#include "hscot/teaching/TeachingSet.hpp"

#include <vector>

namespace hscot {

/// Stage 1 (see above): the kept training environments, in the order taken.
[[nodiscard]] std::vector<int> largestFirstEnvironments(const ConstraintUniverse& universe);

/// Both stages. Throws std::invalid_argument when the universe was not built from these candidates.
[[nodiscard]] TeachingSet teachLargestFirst(const CandidateAtoms& candidates, const ConstraintUniverse& universe);

struct TeacherEntry;
/// "largest-first" in the teacher registry.
[[nodiscard]] TeacherEntry largestFirstTeacher();

}  // namespace hscot
