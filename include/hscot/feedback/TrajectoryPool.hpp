#pragma once
// TrajectoryPool: the random rollouts of one environment that comparisons, E-stops and corrections draw from.
//
// For every non-terminal state s in ascending order, `trajsPerState` random rollouts (feedback/Rollout.hpp:
// uniform actions, successors from T, stop on entering a terminal or after `maxHorizon` steps) start at s.
// Streams: the state's stream is poolStream.child("state", {s}); rollout j of s is drawn from its own stream
// Rng(σ_j), where σ_j is the j-th Rng::nextU64 of the state's stream:
//   τ_{s,j} = randomRollout(mdp, s, maxHorizon, Rng(σ_j)).
// So the pool depends only on the MDP, the options and poolStream (never on the order in which states or
// environments are processed), and any trajectory can be redrawn from its 8-byte seed.
//
// Pool index i = k·trajsPerState + j for the j-th rollout of the k-th non-terminal state. Stored once per
// trajectory, while it is drawn (docs/reference-behaviour.md §12.19: the authors recompute them per query):
//   features(): n × d, row i = Φ(τ_i) = Σ_{t<L_i} γ^t φ(s_{t+1})   (entering convention)
//   returns():  n entries, R_i = w*·Φ(τ_i), summed in index order (so equal Φ give equal R: exact ties are exact)
//   start, length L_i, endedInTerminal and the seed σ_i.
// The states and actions themselves are NOT stored: a paper-sized pool (17,500 rollouts of ~55 steps per
// environment, 40 environments) would take ~300 MB, and writing it costs more than drawing it. trajectory(i)
// redraws τ_i in O(L_i) from σ_i; only the few trajectories an atom needs are ever redrawn. The pool keeps a
// shared copy of its MDP for that, so it does not refer to the family it was built from.

#include "hscot/core/Rng.hpp"
#include "hscot/core/Types.hpp"
#include "hscot/feedback/Trajectory.hpp"
#include "hscot/mdp/Mdp.hpp"

#include <cstdint>
#include <memory>
#include <vector>

namespace hscot {

struct TrajectoryPoolOptions {
  int trajsPerState = 500;  ///< rollouts per non-terminal start state, ≥ 1
  int maxHorizon = 150;     ///< at most this many steps per rollout, ≥ 1
};

/// A half-open range [begin, end) of indices.
struct PoolRange {
  int begin = 0;
  int end = 0;
  [[nodiscard]] int size() const { return end - begin; }
  [[nodiscard]] bool empty() const { return end == begin; }
  bool operator==(const PoolRange&) const = default;
};

class TrajectoryPool {
 public:
  /// An empty pool (no trajectories), e.g. when no requested modality needs one.
  TrajectoryPool() = default;

  /// Draws the pool (see the header comment). `trueReward` (w*, d entries) gives the returns. Throws for bad
  /// options, a bad reward vector, or a pool of more than 2^31 − 1 trajectories.
  [[nodiscard]] static TrajectoryPool build(const Mdp& mdp, const Vector& trueReward,
                                            const TrajectoryPoolOptions& options, const Rng& poolStream);

  /// n, the number of trajectories.
  [[nodiscard]] int size() const { return size_; }
  [[nodiscard]] bool empty() const { return size_ == 0; }
  [[nodiscard]] int featureDim() const { return mdp_ ? mdp_->featureDim() : 0; }
  [[nodiscard]] const TrajectoryPoolOptions& options() const { return options_; }
  /// The MDP the pool was drawn in (a copy); throws for an empty pool.
  [[nodiscard]] const Mdp& mdp() const;

  [[nodiscard]] StateId start(int i) const {
    return startStates_[static_cast<std::size_t>(i / options_.trajsPerState)];
  }
  /// L_i and whether τ_i entered a terminal (redrawn once the rollout data is released).
  [[nodiscard]] int length(int i) const {
    return released_ ? trajectory(i).length() : lengths_[static_cast<std::size_t>(i)];
  }
  [[nodiscard]] bool endedInTerminal(int i) const {
    return released_ ? trajectory(i).endedInTerminal() : ended_[static_cast<std::size_t>(i)] != 0;
  }
  /// σ_i: trajectory i is randomRollout(mdp(), start(i), options().maxHorizon, Rng(σ_i)). (Once the rollout data is
  /// released, σ_i is drawn again from the state's stream: j + 1 numbers for the j-th rollout of its state.)
  [[nodiscard]] std::uint64_t rolloutSeed(int i) const;
  /// Trajectory i, redrawn from its seed (O(L_i)). Throws for an index out of range.
  [[nodiscard]] Trajectory trajectory(int i) const;
  /// s_0..s_L of trajectory i (redrawn; use trajectory(i) when both states and actions are needed).
  [[nodiscard]] std::vector<StateId> states(int i) const { return trajectory(i).states(); }
  /// a_0..a_{L−1} of trajectory i (redrawn).
  [[nodiscard]] std::vector<ActionId> actions(int i) const { return trajectory(i).actions(); }

  /// n × d, row i = Φ(τ_i). These two need the rollout data (they throw once it is released).
  [[nodiscard]] const Matrix& features() const {
    if (released_) throwReleased("features");
    return features_;
  }
  [[nodiscard]] auto feature(int i) const { return features().row(i); }
  /// R_i = w*·Φ(τ_i).
  [[nodiscard]] const Vector& returns() const {
    if (released_) throwReleased("returns");
    return returns_;
  }
  [[nodiscard]] double returnOf(int i) const { return returns()(i); }

  /// Frees Φ, R, σ, L and the end flags of every trajectory (about 8d + 25 bytes each), keeping what redraws them:
  /// the MDP, the options and the pool's stream. The candidate generator calls it once an environment's atoms are
  /// drawn, so a family's pools never sit in memory together (docs/performance.md "Large families").
  void releaseRolloutData();
  [[nodiscard]] bool hasRolloutData() const { return !released_; }

  /// The pool indices of the rollouts that start at s (empty for terminal or unknown states), in pool order.
  [[nodiscard]] PoolRange byStart(StateId s) const;
  /// The start states that have rollouts (the non-terminal states, ascending).
  [[nodiscard]] const std::vector<StateId>& startStates() const { return startStates_; }

 private:
  [[noreturn]] static void throwReleased(const char* what);

  std::shared_ptr<const Mdp> mdp_;
  TrajectoryPoolOptions options_;
  std::shared_ptr<const Rng> stream_;  ///< poolStream of build()
  int size_ = 0;
  bool released_ = false;
  std::vector<std::uint64_t> seeds_;     ///< σ_i
  std::vector<int> lengths_;             ///< L_i
  std::vector<unsigned char> ended_;     ///< endedInTerminal of each trajectory
  std::vector<StateId> startStates_;     ///< the non-terminal states, ascending
  std::vector<PoolRange> rangeByState_;  ///< S entries
  Matrix features_;
  Vector returns_;
};

}  // namespace hscot
