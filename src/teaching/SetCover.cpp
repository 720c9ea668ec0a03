#include "hscot/teaching/SetCover.hpp"

#include "hscot/core/Error.hpp"

#include <algorithm>
#include <queue>
#include <utility>

namespace hscot {
namespace {

/// The demand of every element (`multiplicity` for the target's, 0 for the others), checking every element's range.
std::vector<int> targetDemand(const std::vector<std::vector<int>>& sets, const std::vector<int>& target,
                              int universeSize, int multiplicity) {
  if (universeSize < 0) throwInvalid("greedySetCover: universe size {} is negative", universeSize);
  if (multiplicity < 1) throwInvalid("greedySetCover: multiplicity {} is below 1", multiplicity);
  std::vector<int> demand(static_cast<std::size_t>(universeSize), 0);
  for (const int e : target) {
    if (e < 0 || e >= universeSize) throwInvalid("greedySetCover: target element {} is outside [0, {})", e, universeSize);
    demand[static_cast<std::size_t>(e)] = multiplicity;
  }
  for (std::size_t i = 0; i < sets.size(); ++i)
    for (const int e : sets[i])
      if (e < 0 || e >= universeSize)
        throwInvalid("greedySetCover: set {} has element {} outside [0, {})", i, e, universeSize);
  return demand;
}

/// Σ_e min(occurrences of e in S, demand_e): what picking S would cover (with multiplicity 1: |S ∩ still-wanted|,
/// each element once even if the set lists it twice).
int gainOf(const std::vector<int>& set, const std::vector<int>& demand, std::vector<int>& used) {
  int gain = 0;
  for (const int e : set) {
    const auto u = static_cast<std::size_t>(e);
    if (used[u] < demand[u]) {
      ++used[u];
      ++gain;
    }
  }
  for (const int e : set) used[static_cast<std::size_t>(e)] = 0;
  return gain;
}

void take(const std::vector<int>& set, std::vector<int>& demand, long long& remaining) {
  for (const int e : set) {
    const auto u = static_cast<std::size_t>(e);
    if (demand[u] > 0) {
      --demand[u];
      --remaining;
    }
  }
}

void finish(SetCoverResult& result, const std::vector<int>& demand) {
  for (std::size_t e = 0; e < demand.size(); ++e)
    if (demand[e] > 0) {
      result.uncovered.push_back(static_cast<int>(e));
      result.missing.push_back(demand[e]);
    }
}

long long totalDemand(const std::vector<int>& demand) {
  long long total = 0;
  for (const int d : demand) total += d;
  return total;
}

}  // namespace

SetCoverResult greedySetCover(const std::vector<std::vector<int>>& sets, const std::vector<int>& target,
                              int universeSize) {
  return greedySetMulticover(sets, target, universeSize, 1);
}

SetCoverResult greedySetMulticover(const std::vector<std::vector<int>>& sets, const std::vector<int>& target,
                                   int universeSize, int multiplicity) {
  std::vector<int> demand = targetDemand(sets, target, universeSize, multiplicity);
  std::vector<int> used(demand.size(), 0);
  long long remaining = totalDemand(demand);
  SetCoverResult result;

  // Key (gain, −index): the largest key is the greedy choice. std::priority_queue pops the largest.
  using Entry = std::pair<int, int>;  // (gain, −index)
  std::priority_queue<Entry> queue;
  for (std::size_t i = 0; i < sets.size(); ++i) {
    const int gain = gainOf(sets[i], demand, used);
    ++result.gainEvaluations;
    if (gain > 0) queue.emplace(gain, -static_cast<int>(i));
  }
  while (remaining > 0 && !queue.empty()) {
    const auto [stale, negIndex] = queue.top();
    queue.pop();
    const auto i = static_cast<std::size_t>(-negIndex);
    const int gain = gainOf(sets[i], demand, used);
    ++result.gainEvaluations;
    if (gain == 0) continue;  // can never gain again (submodularity)
    if (!queue.empty() && Entry(gain, negIndex) < queue.top()) {
      queue.emplace(gain, negIndex);  // another set may be better: re-examine in order
      continue;
    }
    result.chosen.push_back(static_cast<int>(i));
    result.gains.push_back(gain);
    take(sets[i], demand, remaining);
  }
  finish(result, demand);
  return result;
}

SetCoverResult naiveGreedySetCover(const std::vector<std::vector<int>>& sets, const std::vector<int>& target,
                                   int universeSize, int multiplicity) {
  std::vector<int> demand = targetDemand(sets, target, universeSize, multiplicity);
  std::vector<int> used(demand.size(), 0);
  std::vector<char> picked(sets.size(), 0);
  long long remaining = totalDemand(demand);
  SetCoverResult result;
  while (remaining > 0) {
    int best = -1;
    int bestGain = 0;
    for (std::size_t i = 0; i < sets.size(); ++i) {
      if (picked[i]) continue;  // each set at most once (with multiplicity > 1 a picked set may still "gain")
      const int gain = gainOf(sets[i], demand, used);
      ++result.gainEvaluations;
      if (gain > bestGain) {  // strict: ties stay with the lowest index
        bestGain = gain;
        best = static_cast<int>(i);
      }
    }
    if (best < 0) break;  // zero gain: the rest cannot be covered
    picked[static_cast<std::size_t>(best)] = 1;
    result.chosen.push_back(best);
    result.gains.push_back(bestGain);
    take(sets[static_cast<std::size_t>(best)], demand, remaining);
  }
  finish(result, demand);
  return result;
}

}  // namespace hscot
