#include "hscot/feedback/CandidateGenerator.hpp"

#include "hscot/core/Error.hpp"
#include "hscot/core/Parallel.hpp"
#include "hscot/core/Rng.hpp"
#include "hscot/core/Stopwatch.hpp"
#include "hscot/feedback/ModalityTable.hpp"

#include <chrono>

namespace hscot {
namespace {

struct EnvironmentWork {
  EnvironmentCandidates candidates;
  double poolSeconds = 0.0;
  PerModality<double> modalitySeconds{};
};

EnvironmentWork generateForEnvironment(const EnvironmentFamily& family, const SolvedEnvironment& solved,
                                       int environment, int familyIndex, const PerModality<int>& queries,
                                       const FeedbackSettings& settings, std::uint64_t seed) {
  const Mdp& mdp = family.mdps[static_cast<std::size_t>(familyIndex)];
  const Vector& w = family.trueReward;
  const Rng root(seed);
  const auto k = static_cast<std::uint64_t>(familyIndex);
  EnvironmentWork work;
  EnvironmentCandidates& out = work.candidates;
  out.environment = environment;
  out.familyIndex = familyIndex;
  out.queries = queries;

  bool needPool = false;
  for (const Modality m : kAllModalities)
    needPool = needPool || (modalityDescriptor(m).usesPool && settings.requested(m) && queries[m] > 0);
  if (needPool) {
    const auto start = StopwatchClock::now();
    out.pool = TrajectoryPool::build(mdp, w, TrajectoryPoolOptions{settings.trajsPerState, settings.rolloutHorizon()},
                                     root.child("pool", {k}));
    work.poolSeconds = secondsSince(start);
  }

  for (const Modality m : kAllModalities) {  // the order of the atom list
    const int begin = static_cast<int>(out.atoms.size());
    if (settings.requested(m)) {
      const auto start = StopwatchClock::now();
      Rng rng = root.child("feedback", {k, static_cast<std::uint64_t>(modalityIndex(m))});
      const ModalityInput input{mdp, solved, out.pool, w, environment, queries[m], settings};
      for (Atom& atom : modalityDescriptor(m).generate(input, rng)) out.atoms.push_back(std::move(atom));
      work.modalitySeconds[m] = secondsSince(start);
    }
    out.modalityRange[m] = PoolRange{begin, static_cast<int>(out.atoms.size())};
  }
  // The atoms are drawn: keep only what redraws a trajectory, so that a family's pools are never in memory together.
  out.pool.releaseRolloutData();
  return work;
}

}  // namespace

std::vector<int> splitBudget(int total, int parts) {
  if (total < 0) throwInvalid("splitBudget: total is {}, expected ≥ 0", total);
  if (parts < 1) throwInvalid("splitBudget: {} parts, expected ≥ 1", parts);
  std::vector<int> shares(static_cast<std::size_t>(parts), total / parts);
  for (int i = 0; i < total % parts; ++i) ++shares[static_cast<std::size_t>(i)];
  return shares;
}

std::size_t CandidateAtoms::totalAtoms() const {
  std::size_t n = 0;
  for (const std::size_t a : atoms) n += a;
  return n;
}

CandidateAtoms generateCandidateAtoms(const EnvironmentFamily& family, const std::vector<SolvedEnvironment>& solved,
                                      const std::vector<int>& trainingEnvironments, const FeedbackSettings& settings,
                                      std::uint64_t seed, unsigned threads) {
  const auto wallStart = StopwatchClock::now();
  settings.validate();
  requireEqual(solved.size(), family.size(), "generateCandidateAtoms: solved environments (one per family member)");
  if (trainingEnvironments.empty())
    throwInvalid("generateCandidateAtoms: trainingEnvironments is empty, expected at least one family index");
  std::vector<unsigned char> seen(family.size(), 0);
  for (std::size_t i = 0; i < trainingEnvironments.size(); ++i) {
    const int k = trainingEnvironments[i];
    if (k < 0 || static_cast<std::size_t>(k) >= family.size())
      throwInvalid("generateCandidateAtoms: trainingEnvironments[{}] = {} is out of range [0, {})", i, k,
                   family.size());
    if (seen[static_cast<std::size_t>(k)] != 0)
      throwInvalid("generateCandidateAtoms: trainingEnvironments lists family index {} twice (entry {})", k, i);
    seen[static_cast<std::size_t>(k)] = 1;
  }

  const int count = static_cast<int>(trainingEnvironments.size());
  const std::vector<int> share = splitBudget(settings.totalBudget, count);
  std::vector<EnvironmentWork> work(trainingEnvironments.size());
  parallelFor(trainingEnvironments.size(), threads, [&](std::size_t i) {
    PerModality<int> queries{};
    for (const Modality m : kAllModalities)
      if (modalityDescriptor(m).budgeted && settings.requested(m)) queries[m] = share[i];
    const int k = trainingEnvironments[i];
    work[i] = generateForEnvironment(family, solved[static_cast<std::size_t>(k)], static_cast<int>(i), k, queries,
                                     settings, seed);
  });

  CandidateAtoms result;
  result.seed = seed;
  result.settings = settings;
  result.environments.reserve(work.size());
  for (EnvironmentWork& w : work) {
    result.timings.pool += w.poolSeconds;
    for (const Modality m : kAllModalities) result.timings.modality[m] += w.modalitySeconds[m];
    for (const Atom& atom : w.candidates.atoms) {
      const Modality m = atom.modality();
      ++result.atoms[m];
      result.rows[m] += atom.rows.size();
      if (!atom.consistentWithTruth) ++result.inconsistentAtoms[m];
    }
    result.environments.push_back(std::move(w.candidates));
  }
  result.timings.wall = secondsSince(wallStart);
  return result;
}

}  // namespace hscot
