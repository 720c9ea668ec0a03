#include "hscot/teaching/LargestFirstTeacher.hpp"

#include "hscot/teaching/Hscot.hpp"
#include "hscot/teaching/TeacherRegistry.hpp"

#include <algorithm>
#include <numeric>

namespace hscot {

std::vector<int> largestFirstEnvironments(const ConstraintUniverse& universe) {
  const std::vector<std::vector<int>>& sets = universe.environmentElements;  // U_k, per training environment
  std::vector<int> order(sets.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return sets[static_cast<std::size_t>(a)].size() > sets[static_cast<std::size_t>(b)].size();
  });
  std::vector<char> covered(universe.size(), 0);
  std::size_t left = universe.size();
  std::vector<int> kept;
  for (const int k : order) {
    if (left == 0) break;
    std::size_t gain = 0;
    for (const int e : sets[static_cast<std::size_t>(k)]) {
      if (covered[static_cast<std::size_t>(e)] == 0) {
        covered[static_cast<std::size_t>(e)] = 1;
        ++gain;
      }
    }
    if (gain > 0) kept.push_back(k);
    left -= gain;
  }
  return kept;
}

TeachingSet teachLargestFirst(const CandidateAtoms& candidates, const ConstraintUniverse& universe) {
  checkUniverseMatches(candidates, universe);
  return coverByAtomsOf(candidates, universe, largestFirstEnvironments(universe)).teaching;
}

TeacherEntry largestFirstTeacher() {
  return {.name = "largest-first",
          .label = "Largest-first",
          .description = "HSCOT's atom cover within the environments taken in decreasing |U_k| until U is covered",
          .teach = [](const TeacherInput& in) {
            TeacherOutput out;
            out.teaching = teachLargestFirst(in.candidates, in.universe);
            out.facts["largest_first_environments"] = out.teaching.selectedEnvironments.size();
            return out;
          }};
}

}  // namespace hscot
