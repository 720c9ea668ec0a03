#include "hscot/teaching/SetCover.hpp"

#include "hscot/core/Error.hpp"

#include <algorithm>
#include <queue>
#include <utility>

namespace hscot {
namespace {

/// Marks the target and checks every element's range.
std::vector<char> targetMask(const std::vector<std::vector<int>>& sets, const std::vector<int>& target,
                             int universeSize) {
  if (universeSize < 0) throwInvalid("greedySetCover: universe size {} is negative", universeSize);
  std::vector<char> wanted(static_cast<std::size_t>(universeSize), 0);
  for (const int e : target) {
    if (e < 0 || e >= universeSize) throwInvalid("greedySetCover: target element {} is outside [0, {})", e, universeSize);
    wanted[static_cast<std::size_t>(e)] = 1;
  }
  for (std::size_t i = 0; i < sets.size(); ++i)
    for (const int e : sets[i])
      if (e < 0 || e >= universeSize)
        throwInvalid("greedySetCover: set {} has element {} outside [0, {})", i, e, universeSize);
  return wanted;
}

/// |S ∩ still-wanted|, counting each element once even if the set lists it twice.
int gainOf(const std::vector<int>& set, const std::vector<char>& wanted, std::vector<char>& seen) {
  int gain = 0;
  for (const int e : set) {
    const auto u = static_cast<std::size_t>(e);
    if (wanted[u] && !seen[u]) {
      seen[u] = 1;
      ++gain;
    }
  }
  for (const int e : set) seen[static_cast<std::size_t>(e)] = 0;
  return gain;
}

void take(const std::vector<int>& set, std::vector<char>& wanted, int& remaining) {
  for (const int e : set) {
    const auto u = static_cast<std::size_t>(e);
    if (wanted[u]) {
      wanted[u] = 0;
      --remaining;
    }
  }
}

void finish(SetCoverResult& result, const std::vector<char>& wanted) {
  for (std::size_t e = 0; e < wanted.size(); ++e)
    if (wanted[e]) result.uncovered.push_back(static_cast<int>(e));
}

int countWanted(const std::vector<char>& wanted) {
  return static_cast<int>(std::count(wanted.begin(), wanted.end(), char{1}));
}

}  // namespace

SetCoverResult greedySetCover(const std::vector<std::vector<int>>& sets, const std::vector<int>& target,
                              int universeSize) {
  std::vector<char> wanted = targetMask(sets, target, universeSize);
  std::vector<char> seen(wanted.size(), 0);
  int remaining = countWanted(wanted);
  SetCoverResult result;

  // Key (gain, −index): the largest key is the greedy choice. std::priority_queue pops the largest.
  using Entry = std::pair<int, int>;  // (gain, −index)
  std::priority_queue<Entry> queue;
  for (std::size_t i = 0; i < sets.size(); ++i) {
    const int gain = gainOf(sets[i], wanted, seen);
    ++result.gainEvaluations;
    if (gain > 0) queue.emplace(gain, -static_cast<int>(i));
  }
  while (remaining > 0 && !queue.empty()) {
    const auto [stale, negIndex] = queue.top();
    queue.pop();
    const auto i = static_cast<std::size_t>(-negIndex);
    const int gain = gainOf(sets[i], wanted, seen);
    ++result.gainEvaluations;
    if (gain == 0) continue;  // can never gain again (submodularity)
    if (!queue.empty() && Entry(gain, negIndex) < queue.top()) {
      queue.emplace(gain, negIndex);  // another set may be better: re-examine in order
      continue;
    }
    result.chosen.push_back(static_cast<int>(i));
    result.gains.push_back(gain);
    take(sets[i], wanted, remaining);
  }
  finish(result, wanted);
  return result;
}

SetCoverResult naiveGreedySetCover(const std::vector<std::vector<int>>& sets, const std::vector<int>& target,
                                   int universeSize) {
  std::vector<char> wanted = targetMask(sets, target, universeSize);
  std::vector<char> seen(wanted.size(), 0);
  int remaining = countWanted(wanted);
  SetCoverResult result;
  while (remaining > 0) {
    int best = -1;
    int bestGain = 0;
    for (std::size_t i = 0; i < sets.size(); ++i) {
      const int gain = gainOf(sets[i], wanted, seen);
      ++result.gainEvaluations;
      if (gain > bestGain) {  // strict: ties stay with the lowest index
        bestGain = gain;
        best = static_cast<int>(i);
      }
    }
    if (best < 0) break;  // zero gain: the rest cannot be covered
    result.chosen.push_back(best);
    result.gains.push_back(bestGain);
    take(sets[static_cast<std::size_t>(best)], wanted, remaining);
  }
  finish(result, wanted);
  return result;
}

}  // namespace hscot
