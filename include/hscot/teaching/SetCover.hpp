#pragma once
// Greedy set cover, the engine of HSCOT's two stages (paper Algorithms S1 and S2).
//
// Given sets S_0..S_{m−1} of elements of {0..n−1} and a target T (the elements to cover), the greedy rule repeats
//
//     pick i maximising gain(i) = |S_i ∩ (T \ covered)|,  ties to the lowest index i;  covered ← covered ∪ S_i
//
// until T is covered or the best gain is 0 (then the uncovered elements are reported: never loops). Each set is
// picked at most once (a picked set has gain 0 afterwards).
//
// Multicover (k-fold cover, multiplicity k ≥ 1): every target element has demand k, and a set covers
//     gain(i) = Σ_e min(occurrences of e in S_i, demand_e)
// units; picking it lowers each demand_e by that many, and a picked set is never picked again. So every element
// ends covered by k distinct sets (an element listed twice by a set, e.g. an environment's set of its atoms'
// elements, counts twice), or the shortfall is reported. k = 1 is the cover above, pick for pick.
//
// Lazy evaluation. Coverage is submodular: a set's gain can only shrink as `covered` grows. So a priority queue of
// stale gains (upper bounds) is enough: pop the top (i, g_stale), recompute g = gain(i); if (g, −i) is at least the
// next entry's (g_stale', −i') in lexicographic order, i is the greedy choice — every other set's true gain is at most
// its stale gain, and a set with the same true gain and a lower index would have a larger key than i's. Otherwise
// push (i, g) back. This picks exactly the sequence of the naive rule (tested on random instances), with far fewer
// gain evaluations.

#include <vector>

namespace hscot {

struct SetCoverResult {
  std::vector<int> chosen;     ///< set indices, in the order picked
  std::vector<int> gains;      ///< newly covered elements of each pick (same length as chosen; all > 0)
  std::vector<int> uncovered;  ///< target elements still short of their demand (ascending); empty when complete
  std::vector<int> missing;    ///< for each uncovered element, how many more covers it needed (1 for k = 1)
  std::size_t gainEvaluations = 0;  ///< how many times a gain was computed (lazy: usually far fewer than naive)

  [[nodiscard]] bool complete() const { return uncovered.empty(); }
};

/// Lazy greedy cover of `target` (elements in [0, universeSize), need not be sorted) by `sets`. Elements of a set
/// outside the target are ignored. Throws std::invalid_argument for an element outside [0, universeSize).
[[nodiscard]] SetCoverResult greedySetCover(const std::vector<std::vector<int>>& sets, const std::vector<int>& target,
                                            int universeSize);

/// Lazy greedy k-fold cover (multiplicity k ≥ 1, see above). Throws std::invalid_argument as greedySetCover, and
/// for k < 1.
[[nodiscard]] SetCoverResult greedySetMulticover(const std::vector<std::vector<int>>& sets,
                                                 const std::vector<int>& target, int universeSize, int multiplicity);

/// The same greedy rule evaluated naively (every gain recomputed at every step): the reference for the tests.
[[nodiscard]] SetCoverResult naiveGreedySetCover(const std::vector<std::vector<int>>& sets,
                                                 const std::vector<int>& target, int universeSize,
                                                 int multiplicity = 1);

}  // namespace hscot
