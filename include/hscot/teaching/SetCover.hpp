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
  std::vector<int> uncovered;  ///< target elements no set covers (ascending); empty when the cover is complete
  std::size_t gainEvaluations = 0;  ///< how many times a gain was computed (lazy: usually far fewer than naive)

  [[nodiscard]] bool complete() const { return uncovered.empty(); }
};

/// Lazy greedy cover of `target` (elements in [0, universeSize), need not be sorted) by `sets`. Elements of a set
/// outside the target are ignored. Throws std::invalid_argument for an element outside [0, universeSize).
[[nodiscard]] SetCoverResult greedySetCover(const std::vector<std::vector<int>>& sets, const std::vector<int>& target,
                                            int universeSize);

/// The same greedy rule evaluated naively (every gain recomputed at every step): the reference for the tests.
[[nodiscard]] SetCoverResult naiveGreedySetCover(const std::vector<std::vector<int>>& sets,
                                                 const std::vector<int>& target, int universeSize);

}  // namespace hscot
