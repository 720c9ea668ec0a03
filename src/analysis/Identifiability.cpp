#include "hscot/analysis/Identifiability.hpp"

#include "AnalysisJson.hpp"
#include "hscot/analysis/Gbec.hpp"
#include "hscot/analysis/LayoutSweep.hpp"
#include "hscot/constraints/ConeGeometry.hpp"
#include "hscot/core/CsvField.hpp"
#include "hscot/core/Error.hpp"
#include "hscot/core/Parallel.hpp"
#include "hscot/core/Tolerances.hpp"
#include "hscot/env/Registry.hpp"
#include "hscot/env/SolvedFamily.hpp"
#include "hscot/lp/LpBackends.hpp"

#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

namespace hscot {
namespace {

using analysis_detail::Json;

int rankOf(const Matrix& rows) { return rowSpan(rows).rank; }

/// Witness threshold: |u·b| of a basis row b, and |u·g| relative to ‖g‖, below this count as zero.
constexpr double kOrthogonal = 1e-9;

}  // namespace

SpanGenerators rowSpan(const Matrix& rows) {
  SpanGenerators s;
  s.generators = rows;
  s.basis.resize(0, rows.cols());
  if (rows.rows() == 0 || rows.cols() == 0) return s;
  const SpaceSplit split = splitSpace(rows, rows.cols());
  s.rank = static_cast<int>(split.rank);
  s.basis = split.rowSpace.transpose();
  return s;
}

SpanGenerators trajectoryDifferenceSpan(const Mdp& mdp) {
  std::set<StateId> entered;  // E = succ(N)
  for (StateId s = 0; s < mdp.numStates(); ++s) {
    if (mdp.isTerminal(s)) continue;
    for (ActionId a = 0; a < mdp.numActions(); ++a)
      for (const Transition& t : mdp.transitions(s, a))
        if (t.probability > 0.0) entered.insert(t.next);
  }
  std::set<StateId> later;  // succ(E ∩ N)
  for (const StateId s : entered) {
    if (mdp.isTerminal(s)) continue;
    for (ActionId a = 0; a < mdp.numActions(); ++a)
      for (const Transition& t : mdp.transitions(s, a))
        if (t.probability > 0.0) later.insert(t.next);
  }
  std::vector<Vector> gens;
  std::set<std::vector<double>> seen;
  const auto add = [&](const Vector& g) {
    if (g.norm() < tolerance::kZeroRow) return;
    if (seen.insert(std::vector<double>(g.data(), g.data() + g.size())).second) gens.push_back(g);
  };
  if (!entered.empty()) {
    const Vector first = mdp.features().row(*entered.begin()).transpose();
    for (const StateId a : entered) add(mdp.features().row(a).transpose() - first);  // φ(a) − φ(e_0)
  }
  for (const StateId c : later) add(mdp.gamma() * mdp.features().row(c).transpose());  // two-step minus prefix
  Matrix g(static_cast<Eigen::Index>(gens.size()), mdp.featureDim());
  for (std::size_t i = 0; i < gens.size(); ++i) g.row(static_cast<Eigen::Index>(i)) = gens[i].transpose();
  SpanGenerators s = rowSpan(g);
  if (g.rows() == 0) s.basis.resize(0, mdp.featureDim());
  return s;
}

TheoremWitness theoremWitness(const SpanGenerators& s1, const SpanGenerators& s2, const Matrix& rows1,
                              const Vector& trueReward, SpanKind kind) {
  TheoremWitness w;
  w.kind = kind;
  const Eigen::Index d = trueReward.size();
  if (s2.generators.rows() == 0 || rankOf(stackRows(s1.basis, s2.basis)) <= s1.rank) return w;
  const Matrix& P = s1.basis;
  const auto offSpan = [&](const Vector& g) -> Vector {
    return P.rows() > 0 ? Vector(g - P.transpose() * (P * g)) : g;
  };
  // z: the generator of S_2 that sticks out of S_1 most (relative to its length).
  Vector u;
  double best = 0.0;
  for (Eigen::Index i = 0; i < s2.generators.rows(); ++i) {
    const Vector g = s2.generators.row(i).transpose();
    const Vector r = offSpan(g);
    if (r.norm() / g.norm() > best) {
      best = r.norm() / g.norm();
      u = r / r.norm();
    }
  }
  if (best <= kOrthogonal) return w;
  // Δ′ ∈ C_2 with u·Δ′ ≠ 0 and the smallest w*·Δ′ / |u·Δ′|.
  double bestRatio = std::numeric_limits<double>::infinity();
  Vector delta;
  for (Eigen::Index i = 0; i < s2.generators.rows(); ++i) {
    Vector g = s2.generators.row(i).transpose();
    if (trueReward.dot(g) < 0.0) g = -g;  // the w*-consistent orientation
    const double ug = u.dot(g);
    if (std::abs(ug) <= kOrthogonal * g.norm()) continue;
    const double ratio = trueReward.dot(g) / std::abs(ug);
    if (ratio < bestRatio) {
      bestRatio = ratio;
      delta = g;
    }
  }
  if (delta.size() == 0) return w;
  if (u.dot(delta) > 0.0) u = -u;  // u·Δ′ < 0
  w.found = true;
  w.u = u;
  w.deltaPrime = delta / delta.norm();
  w.epsilon = bestRatio > 0.0 ? 2.0 * bestRatio : 0.5;
  w.wTilde = trueReward + w.epsilon * u;
  w.orthogonalityResidual = P.rows() > 0 ? (P * u).cwiseAbs().maxCoeff() : 0.0;
  w.firstMinimum = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < rows1.rows(); ++i)
    w.firstMinimum = std::min(w.firstMinimum, rows1.row(i).dot(w.wTilde) / rows1.row(i).norm());
  w.violation = w.wTilde.dot(w.deltaPrime);
  w.inFirst = w.orthogonalityResidual <= kOrthogonal && w.firstMinimum >= -tolerance::kConeImplication;
  w.notInSecond = w.violation < -tolerance::kConeImplication;
  (void)d;
  return w;
}

FamilyIdentifiability analyzeFamilyIdentifiability(const EnvironmentFamily& family, unsigned threads) {
  FamilyIdentifiability f;
  f.family = family.name;
  f.dimension = static_cast<int>(family.trueReward.size());
  f.environments = static_cast<int>(family.size());
  const std::vector<SolvedEnvironment> solved = solveFamily(family, threads);
  std::vector<SpanGenerators> traj(family.size()), demo(family.size());
  std::vector<Matrix> gbecRows(family.size());
  parallelFor(family.size(), threads, [&](std::size_t k) {
    const auto solver = makeDefaultLpSolver();
    traj[k] = trajectoryDifferenceSpan(family.mdps[k]);
    gbecRows[k] = optimalDemonstrationGbec(family.mdps[k], solved[k], family.trueReward, *solver).rows;
    demo[k] = rowSpan(gbecRows[k]);
    if (demo[k].basis.cols() == 0) demo[k].basis.resize(0, f.dimension);
  });
  for (std::size_t k = 0; k < family.size(); ++k) {
    f.trajectoryRanks.push_back(traj[k].rank);
    f.demonstrationRanks.push_back(demo[k].rank);
  }
  const auto envsToFull = [&](const std::vector<SpanGenerators>& spans) {
    Matrix acc(0, f.dimension);
    for (std::size_t k = 0; k < spans.size(); ++k) {
      acc = stackRows(acc, spans[k].basis);
      if (rankOf(acc) == f.dimension) return static_cast<int>(k) + 1;
    }
    return -1;
  };
  f.trajectoryEnvsToFull = envsToFull(traj);
  f.demonstrationEnvsToFull = envsToFull(demo);
  {  // greedy: the environment adding the most rank first
    Matrix acc(0, f.dimension);
    std::vector<bool> used(family.size(), false);
    int rank = 0;
    for (int step = 1; step <= f.environments; ++step) {
      int bestGain = 0;
      std::size_t bestK = 0;
      for (std::size_t k = 0; k < family.size(); ++k) {
        if (used[k]) continue;
        const int gain = rankOf(stackRows(acc, demo[k].basis)) - rank;
        if (gain > bestGain) {
          bestGain = gain;
          bestK = k;
        }
      }
      if (bestGain == 0) break;
      used[bestK] = true;
      acc = stackRows(acc, demo[bestK].basis);
      rank += bestGain;
      if (rank == f.dimension) {
        f.demonstrationGreedyToFull = step;
        break;
      }
    }
  }
  for (std::size_t i = 0; i < family.size(); ++i)
    for (std::size_t j = 0; j < family.size(); ++j) {
      if (i == j) continue;
      if (rankOf(stackRows(traj[i].basis, traj[j].basis)) > traj[i].rank) {
        ++f.trajectoryPairs;
        if (!f.trajectoryWitness.found) {
          f.trajectoryWitness = theoremWitness(traj[i], traj[j], gbecRows[i], family.trueReward, SpanKind::Trajectory);
          f.trajectoryWitness.first = static_cast<int>(i);
          f.trajectoryWitness.second = static_cast<int>(j);
        }
      }
      if (rankOf(stackRows(demo[i].basis, demo[j].basis)) > demo[i].rank) {
        ++f.demonstrationPairs;
        if (!f.demonstrationWitness.found) {
          f.demonstrationWitness =
              theoremWitness(demo[i], demo[j], gbecRows[i], family.trueReward, SpanKind::Demonstration);
          f.demonstrationWitness.first = static_cast<int>(i);
          f.demonstrationWitness.second = static_cast<int>(j);
        }
      }
    }
  return f;
}

EnvironmentFamily identifiabilityIllustration() {
  EnvironmentFamily family;
  family.name = "2x3 colours {0,1} vs {0,1,2}";
  family.trueReward = Vector{{-1.0, -0.25, -0.5}};
  family.trueReward /= family.trueReward.norm();
  family.mdps.push_back(buildColourGridMdp({1, 0, 1, 1, 1, 1}, 2, 3));
  family.mdps.push_back(buildColourGridMdp({1, 1, 1, 1, 0, 2}, 0, 3));
  return family;
}

IdentifiabilityResult runIdentifiability(const IdentifiabilityOptions& options) {
  IdentifiabilityResult result;
  result.options = options;
  for (const std::string& name : options.families)
    result.families.push_back(analyzeFamilyIdentifiability(makeEnvironmentFamily(name, options.seed), options.threads));
  if (options.illustration)
    result.families.push_back(analyzeFamilyIdentifiability(identifiabilityIllustration(), options.threads));
  return result;
}

namespace {

Json witnessJson(const TheoremWitness& w) {
  using analysis_detail::number;
  using analysis_detail::toJsonVector;
  if (!w.found) return Json(nullptr);
  return {{"first", w.first},
          {"second", w.second},
          {"u", toJsonVector(w.u)},
          {"epsilon", w.epsilon},
          {"w_tilde", toJsonVector(w.wTilde)},
          {"delta_prime", toJsonVector(w.deltaPrime)},
          {"orthogonality_residual", w.orthogonalityResidual},
          {"first_min_margin", number(w.firstMinimum)},
          {"violation", w.violation},
          {"in_first", w.inFirst},
          {"not_in_second", w.notInSecond}};
}

}  // namespace

nlohmann::ordered_json toJson(const IdentifiabilityResult& result) {
  Json j;
  j["analysis"] = "identifiability";
  j["seed"] = result.options.seed;
  Json families = Json::array();
  for (const FamilyIdentifiability& f : result.families) {
    Json fj;
    fj["family"] = f.family;
    fj["d"] = f.dimension;
    fj["environments"] = f.environments;
    fj["trajectory_ranks"] = f.trajectoryRanks;
    fj["demonstration_ranks"] = f.demonstrationRanks;
    fj["trajectory_envs_to_full"] = f.trajectoryEnvsToFull;
    fj["demonstration_envs_to_full"] = f.demonstrationEnvsToFull;
    fj["demonstration_greedy_to_full"] = f.demonstrationGreedyToFull;
    fj["trajectory_pairs"] = f.trajectoryPairs;
    fj["demonstration_pairs"] = f.demonstrationPairs;
    fj["trajectory_witness"] = witnessJson(f.trajectoryWitness);
    fj["demonstration_witness"] = witnessJson(f.demonstrationWitness);
    families.push_back(fj);
  }
  j["families"] = families;
  return j;
}

std::string toCsv(const IdentifiabilityResult& result) {
  std::string out = "family,environment,d,trajectory_rank,demonstration_rank\n";
  for (const FamilyIdentifiability& f : result.families)
    for (std::size_t k = 0; k < f.trajectoryRanks.size(); ++k)
      out += fmt::format("{},{},{},{},{}\n", quotedCsvField(f.family), k, f.dimension, f.trajectoryRanks[k],
                         f.demonstrationRanks[k]);
  return out;
}

}  // namespace hscot
