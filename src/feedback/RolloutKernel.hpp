#pragma once
// Internal to src/feedback: the inner loop of randomRollout without storing the trajectory, for the pool and the
// correction search. It draws exactly the numbers randomRollout draws (sampleUniformAction, then sampleSuccessor,
// which draws nothing for a single successor — here read from a table) and accumulates Φ with the operations of
// detail::accumulateFeatureCount, so its Φ and length are those of randomRollout(mdp, start, horizon, rng) bit for
// bit (tests/feedback/TrajectoryPoolTest.cpp checks it).
//
// For d ≤ 8, Φ is summed in registers (d fixed at compile time). Above, only the non-zero entries of φ(s') are added:
// for finite features φ_k(s') = 0 adds γ^t·0 = +0, and x + (+0) = x for every x except −0, which Φ_k never is (it
// starts at +0, and a sum of finite numbers is −0 only if both terms are). So skipping zeros changes no bit, and a
// one-hot step costs one addition instead of d.

#include "hscot/core/Rng.hpp"
#include "hscot/feedback/Rollout.hpp"
#include "hscot/mdp/Mdp.hpp"

#include <array>
#include <cstddef>
#include <vector>

namespace hscot::detail {

class RolloutKernel {
 public:
  explicit RolloutKernel(const Mdp& mdp)
      : mdp_(mdp),
        actions_(static_cast<std::size_t>(mdp.numActions())),
        dimension_(static_cast<std::size_t>(mdp.featureDim())),
        features_(mdp.features().data()),
        gamma_(mdp.gamma()),
        next_(static_cast<std::size_t>(mdp.numStates()) * actions_, -1),
        terminal_(static_cast<std::size_t>(mdp.numStates()), 0),
        nonZeroBegin_(static_cast<std::size_t>(mdp.numStates()) + 1, 0) {
    for (StateId s = 0; s < mdp.numStates(); ++s) {
      const double* row = features_ + static_cast<std::size_t>(s) * dimension_;
      for (std::size_t k = 0; k < dimension_; ++k)
        if (row[k] != 0.0) nonZero_.push_back({k, row[k]});
      nonZeroBegin_[static_cast<std::size_t>(s) + 1] = nonZero_.size();
      oneEntry_ = oneEntry_ && nonZero_.size() - nonZeroBegin_[static_cast<std::size_t>(s)] <= 1;
      terminal_[static_cast<std::size_t>(s)] = mdp.isTerminal(s) ? 1 : 0;
      for (ActionId a = 0; a < mdp.numActions(); ++a) {
        const auto successors = mdp.transitions(s, a);
        if (successors.size() == 1)
          next_[static_cast<std::size_t>(s) * actions_ + static_cast<std::size_t>(a)] = successors.front().next;
      }
    }
    if (oneEntry_) {
      single_.assign(static_cast<std::size_t>(mdp.numStates()), NonZero{0, 0.0});
      for (std::size_t s = 0; s + 1 < nonZeroBegin_.size(); ++s)
        if (nonZeroBegin_[s + 1] > nonZeroBegin_[s]) single_[s] = nonZero_[nonZeroBegin_[s]];
    }
  }

  struct Outcome {
    int length = 0;
    bool endedInTerminal = false;
  };

  /// Draws one random rollout; phi[0..d) receives Φ.
  Outcome run(StateId start, int horizon, Rng& rng, double* phi) const {
    switch (dimension_) {  // small d: Φ in registers
      case 1: return dense<1>(start, horizon, rng, phi);
      case 2: return dense<2>(start, horizon, rng, phi);
      case 3: return dense<3>(start, horizon, rng, phi);
      case 4: return dense<4>(start, horizon, rng, phi);
      case 5: return dense<5>(start, horizon, rng, phi);
      case 6: return dense<6>(start, horizon, rng, phi);
      case 7: return dense<7>(start, horizon, rng, phi);
      case 8: return dense<8>(start, horizon, rng, phi);
      default: break;
    }
    for (std::size_t k = 0; k < dimension_; ++k) phi[k] = 0.0;
    if (oneEntry_) {
      return walk(start, horizon, rng, [&](std::size_t entered, double discount) {
        phi[single_[entered].index] += discount * single_[entered].value;
      });
    }
    return walk(start, horizon, rng, [&](std::size_t entered, double discount) {
      for (std::size_t j = nonZeroBegin_[entered]; j < nonZeroBegin_[entered + 1]; ++j)
        phi[nonZero_[j].index] += discount * nonZero_[j].value;
    });
  }

 private:
  /// d = D known at compile time: every entry added (zeros included) into D accumulators the compiler keeps in
  /// registers, then stored once; the same additions in the same order per entry as the loops below.
  template <std::size_t D>
  Outcome dense(StateId start, int horizon, Rng& rng, double* phi) const {
    std::array<double, D> sum{};
    const Outcome outcome = walk(start, horizon, rng, [&](std::size_t entered, double discount) {
      const double* f = features_ + entered * D;
      for (std::size_t k = 0; k < D; ++k) sum[k] += discount * f[k];
    });
    for (std::size_t k = 0; k < D; ++k) phi[k] = sum[k];
    return outcome;
  }

  /// The walk; add(s', γ^t) accumulates γ^t φ(s') for each state entered. (With oneEntry_, every φ(s) has at most one
  /// non-zero entry, read without a loop; a state with none adds γ^t·0 = +0 to Φ_0, which changes no bit.)
  template <typename Add>
  Outcome walk(StateId start, int horizon, Rng& rng, Add&& add) const {
    double discount = 1.0;
    StateId current = start;
    int length = 0;
    while (length < horizon && terminal_[static_cast<std::size_t>(current)] == 0) {
      const ActionId a = uniformAction(actions_, rng);
      const StateId fixed = next_[static_cast<std::size_t>(current) * actions_ + static_cast<std::size_t>(a)];
      current = fixed >= 0 ? fixed : sampleSuccessor(mdp_, current, a, rng);
      add(static_cast<std::size_t>(current), discount);
      discount *= gamma_;
      ++length;
    }
    return {length, terminal_[static_cast<std::size_t>(current)] != 0};
  }

  const Mdp& mdp_;
  std::size_t actions_;
  std::size_t dimension_;
  const double* features_;
  double gamma_;
  std::vector<StateId> next_;  ///< the successor of (s, a) when it is unique, else −1
  std::vector<unsigned char> terminal_;
  struct NonZero {
    std::size_t index;
    double value;
  };
  std::vector<NonZero> nonZero_;          ///< the non-zero φ_k(s), state by state
  std::vector<std::size_t> nonZeroBegin_;  ///< state s's entries are nonZero_[begin[s], begin[s + 1])
  bool oneEntry_ = true;
  std::vector<NonZero> single_;  ///< when oneEntry_: state s's entry, or {0, 0.0}
};

}  // namespace hscot::detail
