// Reward distances; the definitions and the reduction of EPIC for state rewards are in
// include/hscot/evaluation/RewardDistance.hpp.

#include "hscot/evaluation/RewardDistance.hpp"

#include "hscot/core/Error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hscot {
namespace {

constexpr double kUndefined = std::numeric_limits<double>::quiet_NaN();

}  // namespace

double cosineSimilarity(const Vector& a, const Vector& b) {
  if (a.size() != b.size()) throwInvalid("cosineSimilarity: {} and {} entries", a.size(), b.size());
  if (!a.allFinite() || !b.allFinite()) throwInvalid("cosineSimilarity: a non-finite entry");
  const double norms = a.norm() * b.norm();
  return norms == 0.0 ? kUndefined : a.dot(b) / norms;
}

Vector coverageStateDistribution(const Mdp& mdp) {
  Vector q = Vector::Zero(mdp.numStates());
  int covered = 0;
  for (StateId s = 0; s < mdp.numStates(); ++s) {
    if (mdp.isTerminal(s)) continue;
    int actions = 0;
    for (ActionId a = 0; a < mdp.numActions(); ++a) actions += mdp.transitions(s, a).empty() ? 0 : 1;
    if (actions == 0) continue;
    ++covered;
    for (ActionId a = 0; a < mdp.numActions(); ++a)
      for (const Transition& t : mdp.transitions(s, a)) q(t.next) += t.probability / actions;
  }
  if (covered > 0) q /= covered;
  return q;
}

double epicDistance(const Mdp& mdp, const Vector& a, const Vector& b) {
  const Vector ra = mdp.stateRewards(a), rb = mdp.stateRewards(b);
  const Vector q = coverageStateDistribution(mdp);
  const double meanA = q.dot(ra), meanB = q.dot(rb);
  const Vector da = ra.array() - meanA, db = rb.array() - meanB;
  const double varA = q.dot(da.cwiseProduct(da)), varB = q.dot(db.cwiseProduct(db));
  // Constant under q, up to rounding relative to the rewards' size.
  const auto constant = [](double variance, const Vector& r) {
    const double scale = std::max(1.0, r.cwiseAbs().maxCoeff());
    return !(variance > 1e-24 * scale * scale);
  };
  if (constant(varA, ra) || constant(varB, rb)) return kUndefined;
  const double rho = std::clamp(q.dot(da.cwiseProduct(db)) / std::sqrt(varA * varB), -1.0, 1.0);
  return std::sqrt(std::max(0.0, (1.0 - rho) / 2.0));
}

RewardDistances rewardDistances(const EnvironmentFamily& family, const std::vector<int>& environments,
                                const Vector& learnedReward) {
  RewardDistances out;
  out.cosine = cosineSimilarity(learnedReward, family.trueReward);
  double sum = 0.0;
  int defined = 0;
  for (const int k : environments) {
    if (k < 0 || static_cast<std::size_t>(k) >= family.size())
      throwInvalid("rewardDistances: environment {} is outside the family's {}", k, family.size());
    const double d = epicDistance(family.mdps[static_cast<std::size_t>(k)], learnedReward, family.trueReward);
    out.epic.push_back(d);
    if (!std::isnan(d)) {
      sum += d;
      ++defined;
    }
  }
  out.meanEpic = defined > 0 ? sum / defined : kUndefined;
  return out;
}

}  // namespace hscot
