#pragma once
// Comparison atoms (paper §2.2, Bradley–Terry): the teacher says which of two pool trajectories it prefers.
//
// Each query draws two distinct pool indices i ≠ j uniformly (i = below(n), then j uniform over the rest), with
// gain R_i − R_j (returns under w*, stored in the pool):
//   an exact tie R_i == R_j gives no atom, for every teacher (the query is consumed, no retry:
//   docs/reference-behaviour.md §4.4);
//   otherwise the teacher model answers (feedback/TeacherModel.hpp; gain g = R_i − R_j): rational, the higher
//   return; boltzmann:β, i with probability σ(β g); mistake:p, the rational answer flipped with probability p;
//   skip:δ, none when |g| < δ; equal:δ, "can't tell" when |g| < δ; myopic:γ', the higher return under γ'.
//   The atom is (τ+, τ−) with the single row  v = Φ(τ+) − Φ(τ−); a "can't tell" atom is (τ_i, τ_j) with the rows
//   v and −v (EqualAnswers::Pair) or is not made (None).
// Pairs may repeat across queries. A Boltzmann teacher's row is violated by w* with probability σ(−β |R_i − R_j|).

#include "hscot/core/Rng.hpp"
#include "hscot/feedback/Atom.hpp"
#include "hscot/feedback/TrajectoryPool.hpp"

#include <vector>

namespace hscot {

/// `queries` comparison queries on the pool (none when it has fewer than two trajectories).
[[nodiscard]] std::vector<Atom> generateComparisonAtoms(const TrajectoryPool& pool, const Vector& trueReward,
                                                        int environment, int queries, const TeacherModel& teacher,
                                                        EqualAnswers equalAnswers, Rng& rng);

}  // namespace hscot
