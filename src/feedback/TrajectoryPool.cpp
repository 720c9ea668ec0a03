#include "hscot/feedback/TrajectoryPool.hpp"

#include "FeatureSum.hpp"
#include "RolloutKernel.hpp"
#include "hscot/core/Error.hpp"
#include "hscot/feedback/Rollout.hpp"

#include <limits>

namespace hscot {

TrajectoryPool TrajectoryPool::build(const Mdp& mdp, const Vector& trueReward, const TrajectoryPoolOptions& options,
                                     const Rng& poolStream) {
  if (options.trajsPerState < 1)
    throwInvalid("TrajectoryPool in Mdp '{}': trajsPerState is {}, expected ≥ 1", mdp.name(), options.trajsPerState);
  if (options.maxHorizon < 1)
    throwInvalid("TrajectoryPool in Mdp '{}': maxHorizon is {}, expected ≥ 1", mdp.name(), options.maxHorizon);
  requireRewardWeights(mdp, trueReward, "TrajectoryPool (true reward)");
  const auto total = static_cast<std::int64_t>(mdp.numNonTerminal()) * options.trajsPerState;
  if (total > std::numeric_limits<int>::max())
    throwInvalid(
        "TrajectoryPool in Mdp '{}': {} non-terminal states × {} rollouts = {} trajectories, expected at "
        "most {}",
        mdp.name(), mdp.numNonTerminal(), options.trajsPerState, total, std::numeric_limits<int>::max());

  TrajectoryPool pool;
  pool.mdp_ = std::make_shared<const Mdp>(mdp);
  pool.options_ = options;
  pool.stream_ = std::make_shared<const Rng>(poolStream);
  pool.size_ = static_cast<int>(total);
  const auto n = static_cast<std::size_t>(total);
  const auto d = static_cast<std::size_t>(mdp.featureDim());
  pool.seeds_.reserve(n);
  pool.lengths_.reserve(n);
  pool.ended_.reserve(n);
  pool.rangeByState_.assign(static_cast<std::size_t>(mdp.numStates()), PoolRange{});
  pool.features_.resize(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(d));
  pool.returns_.resize(static_cast<Eigen::Index>(n));
  const detail::RolloutKernel kernel(mdp);

  int index = 0;
  for (StateId s = 0; s < mdp.numStates(); ++s) {
    if (mdp.isTerminal(s)) continue;
    pool.startStates_.push_back(s);
    pool.rangeByState_[static_cast<std::size_t>(s)] = PoolRange{index, index + options.trajsPerState};
    Rng stateStream = poolStream.child("state", {static_cast<std::uint64_t>(s)});
    for (int j = 0; j < options.trajsPerState; ++j, ++index) {
      const std::uint64_t seed = stateStream.nextU64();
      Rng rng(seed);
      double* phi = pool.features_.data() + static_cast<std::size_t>(index) * d;
      const detail::RolloutKernel::Outcome outcome = kernel.run(s, options.maxHorizon, rng, phi);
      pool.seeds_.push_back(seed);
      pool.lengths_.push_back(outcome.length);
      pool.ended_.push_back(outcome.endedInTerminal ? 1 : 0);
      pool.returns_(index) = detail::orderedDot(trueReward, phi);
    }
  }
  return pool;
}

const Mdp& TrajectoryPool::mdp() const {
  if (!mdp_) throwInvalid("TrajectoryPool::mdp: the pool is empty and has no MDP");
  return *mdp_;
}

Trajectory TrajectoryPool::trajectory(int i) const {
  if (i < 0 || i >= size()) throwInvalid("TrajectoryPool::trajectory: index {} is out of range [0, {})", i, size());
  Rng rng(rolloutSeed(i));
  return randomRollout(*mdp_, start(i), options_.maxHorizon, rng);
}

std::uint64_t TrajectoryPool::rolloutSeed(int i) const {
  if (!released_) return seeds_[static_cast<std::size_t>(i)];
  const int j = i % options_.trajsPerState;
  Rng stateStream = stream_->child("state", {static_cast<std::uint64_t>(start(i))});
  for (int k = 0; k < j; ++k) (void)stateStream.nextU64();
  return stateStream.nextU64();
}

void TrajectoryPool::throwReleased(const char* what) {
  throwInvalid("TrajectoryPool::{}: the pool's rollout data was released (TrajectoryPool::releaseRolloutData)", what);
}

void TrajectoryPool::releaseRolloutData() {
  released_ = true;
  features_ = Matrix();
  returns_ = Vector();
  std::vector<std::uint64_t>().swap(seeds_);
  std::vector<int>().swap(lengths_);
  std::vector<unsigned char>().swap(ended_);
}

PoolRange TrajectoryPool::byStart(StateId s) const {
  if (s < 0 || static_cast<std::size_t>(s) >= rangeByState_.size()) return {};
  return rangeByState_[static_cast<std::size_t>(s)];
}

}  // namespace hscot
