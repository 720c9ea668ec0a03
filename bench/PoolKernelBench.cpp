// The trajectory-pool kernel against a plain loop that does the same work (docs/performance.md "The pool kernel").
//   BM_TrajectoryPoolPaperGridWorld  TrajectoryPool::build for the 40 training layouts of the paper's GridWorld
//     (seed 1337): 500 rollouts per state, horizon 150. Counter ns_per_step = time / rollout steps.
//   BM_PlainRolloutLoopPaperGridWorld  the same rollouts written as the plainest loop: xoshiro256** seeded per
//     rollout, a uniform action from the top bits, a successor table, the one-hot features added into a discounted
//     sum of d doubles per step. No checks, no pool bookkeeping: the floor the kernel is measured against.
// Both on one thread; family generation and solving are outside the timed region.
#include "hscot/env/Registry.hpp"
#include "hscot/feedback/TrajectoryPool.hpp"

#include <benchmark/benchmark.h>

#include <bit>
#include <cstdint>
#include <vector>

namespace {

constexpr int kTrainingLayouts = 40;
constexpr hscot::TrajectoryPoolOptions kPaperPool{500, 150};

const hscot::EnvironmentFamily& paperGridWorld() {
  static const hscot::EnvironmentFamily family = hscot::makeEnvironmentFamily("gridworld", 1337);
  return family;
}

void BM_TrajectoryPoolPaperGridWorld(benchmark::State& state) {
  const hscot::EnvironmentFamily& family = paperGridWorld();
  const hscot::Rng root(1337);
  double steps = 0.0;
  for (auto _ : state) {
    steps = 0.0;
    for (int k = 0; k < kTrainingLayouts; ++k) {
      const hscot::Mdp& mdp = family.mdps[static_cast<std::size_t>(k)];
      const hscot::TrajectoryPool pool = hscot::TrajectoryPool::build(
          mdp, family.trueReward, kPaperPool, root.child("pool", {static_cast<std::uint64_t>(k)}));
      for (int i = 0; i < pool.size(); ++i) steps += pool.length(i);
      benchmark::DoNotOptimize(pool.features().data());
    }
  }
  state.counters["steps"] = steps;
  state.counters["ns_per_step"] =
      benchmark::Counter(steps * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_TrajectoryPoolPaperGridWorld)->Unit(benchmark::kMillisecond);

/// xoshiro256** seeded through SplitMix64, written out in full: the reference loop's generator.
struct PlainXoshiro {
  std::uint64_t s[4];
  explicit PlainXoshiro(std::uint64_t seed) {
    for (auto& word : s) {
      seed += 0x9e3779b97f4a7c15ULL;
      std::uint64_t z = seed;
      z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
      z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
      word = z ^ (z >> 31);
    }
  }
  std::uint64_t next() {
    const std::uint64_t result = std::rotl(s[1] * 5, 7) * 9;
    const std::uint64_t t = s[1] << 17;
    s[2] ^= s[0];
    s[3] ^= s[1];
    s[1] ^= s[2];
    s[0] ^= s[3];
    s[2] ^= t;
    s[3] = std::rotl(s[3], 45);
    return result;
  }
};

void BM_PlainRolloutLoopPaperGridWorld(benchmark::State& state) {
  const hscot::EnvironmentFamily& family = paperGridWorld();
  double steps = 0.0;
  for (auto _ : state) {
    steps = 0.0;
    for (int k = 0; k < kTrainingLayouts; ++k) {
      const hscot::Mdp& mdp = family.mdps[static_cast<std::size_t>(k)];
      const auto S = static_cast<std::size_t>(mdp.numStates());
      const auto A = static_cast<std::size_t>(mdp.numActions());
      const auto d = static_cast<std::size_t>(mdp.featureDim());
      std::vector<int> next(S * A);
      std::vector<char> terminal(S);
      for (std::size_t s = 0; s < S; ++s) {
        terminal[s] = mdp.isTerminal(static_cast<hscot::StateId>(s)) ? 1 : 0;
        for (std::size_t a = 0; a < A; ++a)
          next[s * A + a] =
              mdp.transitions(static_cast<hscot::StateId>(s), static_cast<hscot::ActionId>(a)).front().next;
      }
      const double* features = mdp.features().data();
      const double gamma = mdp.gamma();
      std::vector<double> phi(static_cast<std::size_t>(mdp.numNonTerminal() * kPaperPool.trajsPerState) * d);
      std::size_t row = 0;
      std::uint64_t seed = static_cast<std::uint64_t>(k) * 0x9e3779b97f4a7c15ULL;
      for (std::size_t start = 0; start < S; ++start) {
        if (terminal[start] != 0) continue;
        for (int j = 0; j < kPaperPool.trajsPerState; ++j, ++row) {
          PlainXoshiro rng(++seed);
          double* out = phi.data() + row * d;
          double discount = 1.0;
          std::size_t current = start;
          int length = 0;
          while (length < kPaperPool.maxHorizon && terminal[current] == 0) {
            const std::size_t a = static_cast<std::size_t>(rng.next() >> 62);  // four actions
            current = static_cast<std::size_t>(next[current * A + a]);
            const double* entered = features + current * d;
            for (std::size_t f = 0; f < d; ++f) out[f] += discount * entered[f];
            discount *= gamma;
            ++length;
          }
          steps += length;
        }
      }
      benchmark::DoNotOptimize(phi.data());
    }
  }
  state.counters["steps"] = steps;
  state.counters["ns_per_step"] =
      benchmark::Counter(steps * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_PlainRolloutLoopPaperGridWorld)->Unit(benchmark::kMillisecond);

}  // namespace
