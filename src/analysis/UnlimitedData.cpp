#include "hscot/analysis/UnlimitedData.hpp"

#include "AnalysisJson.hpp"
#include "hscot/analysis/LayoutSweep.hpp"
#include "hscot/constraints/ConeGeometry.hpp"
#include "hscot/constraints/ConeImplication.hpp"
#include "hscot/constraints/Redundancy.hpp"
#include "hscot/core/CsvField.hpp"
#include "hscot/core/Error.hpp"
#include "hscot/core/Parallel.hpp"
#include "hscot/core/Tolerances.hpp"
#include "hscot/env/TwoMdpExample.hpp"
#include "hscot/feedback/EStop.hpp"
#include "hscot/lp/LpBackends.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace hscot {
namespace {

using analysis_detail::Json;

std::vector<double> key(const Vector& v) { return {v.data(), v.data() + v.size()}; }

/// Unit rows, deduplicated by direction rounded to 1e-10, then reduced to an irredundant description.
Matrix irredundant(const std::vector<Vector>& rows, Eigen::Index d, LpSolver& solver) {
  std::set<std::vector<long long>> seen;
  std::vector<Vector> unit;
  for (const Vector& v : rows) {
    if (isZeroRow(v)) continue;
    const Vector u = v / v.norm();
    std::vector<long long> k;
    for (Eigen::Index j = 0; j < d; ++j) k.push_back(std::llround(u(j) * 1e10));
    if (seen.insert(k).second) unit.push_back(u);
  }
  Matrix V(static_cast<Eigen::Index>(unit.size()), d);
  for (std::size_t i = 0; i < unit.size(); ++i) V.row(static_cast<Eigen::Index>(i)) = unit[i].transpose();
  if (V.rows() == 0) return V;
  const RedundancyResult reduced = removeRedundantRows(V, solver);
  Matrix out(static_cast<Eigen::Index>(reduced.kept.size()), d);
  for (std::size_t k = 0; k < reduced.kept.size(); ++k)
    out.row(static_cast<Eigen::Index>(k)) = V.row(static_cast<Eigen::Index>(reduced.kept[k]));
  return out;
}

/// Rows between consecutive return levels of the given (distinct) feature counts.
void consecutiveLevelRows(const std::vector<std::pair<double, Vector>>& items, std::vector<Vector>& rows) {
  std::vector<std::pair<double, Vector>> sorted = items;
  std::sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::vector<std::size_t>> levels;
  for (std::size_t i = 0; i < sorted.size(); ++i) {
    if (levels.empty() || sorted[i].first - sorted[levels.back().front()].first > kReturnTie) levels.push_back({});
    levels.back().push_back(i);
  }
  for (std::size_t l = 0; l + 1 < levels.size(); ++l)
    for (const std::size_t hi : levels[l + 1])
      for (const std::size_t lo : levels[l]) rows.push_back(sorted[hi].second - sorted[lo].second);
}

bool coneInside(const Matrix& by, const Matrix& implied, LpSolver& solver, int* failures = nullptr) {
  int bad = 0;
  for (Eigen::Index i = 0; i < implied.rows(); ++i)
    if (!coneImplies(by, implied.row(i).transpose(), solver).implied()) ++bad;
  if (failures) *failures = bad;
  return bad == 0;
}

}  // namespace

std::string_view toString(UnlimitedRegion region) {
  switch (region) {
    case UnlimitedRegion::Comparison: return "comparison";
    case UnlimitedRegion::Demonstration: return "demonstration";
    case UnlimitedRegion::Correction: return "correction";
    case UnlimitedRegion::EStop: return "estop";
  }
  return "unknown";
}

EpisodeSet enumerateEpisodes(const Mdp& mdp, const Vector& trueReward, const EnumerationOptions& options) {
  requireRewardWeights(mdp, trueReward, "enumerateEpisodes");
  if (options.horizon < 1) throwInvalid("enumerateEpisodes: horizon {} must be at least 1", options.horizon);
  EpisodeSet out;
  std::vector<std::vector<StateId>> episodes;
  std::vector<Vector> features;
  // Depth-first over distinct successor states: a path is a state sequence, whichever actions produce it.
  struct Node {
    std::vector<StateId> path;
    Vector phi;
    double discount;
  };
  for (StateId s0 = 0; s0 < mdp.numStates(); ++s0) {
    if (mdp.isTerminal(s0)) continue;
    std::vector<Node> stack{{{s0}, Vector::Zero(mdp.featureDim()), 1.0}};
    while (!stack.empty()) {
      Node node = std::move(stack.back());
      stack.pop_back();
      const StateId s = node.path.back();
      std::set<StateId> next;
      for (ActionId a = 0; a < mdp.numActions(); ++a)
        for (const Transition& t : mdp.transitions(s, a))
          if (t.probability > 0.0) next.insert(t.next);
      for (auto it = next.rbegin(); it != next.rend(); ++it) {
        Node child{node.path, node.phi + node.discount * mdp.features().row(*it).transpose(), node.discount * mdp.gamma()};
        child.path.push_back(*it);
        if (mdp.isTerminal(*it)) {
          episodes.push_back(std::move(child.path));
          features.push_back(std::move(child.phi));
          if (static_cast<std::int64_t>(episodes.size()) > options.maxEpisodes)
            throwInvalid("enumerateEpisodes: more than {} episodes within horizon {}", options.maxEpisodes, options.horizon);
        } else if (static_cast<int>(child.path.size()) - 1 < options.horizon) {
          stack.push_back(std::move(child));
        } else {
          ++out.truncated;
        }
      }
    }
  }
  out.states = std::move(episodes);
  out.features.resize(static_cast<Eigen::Index>(features.size()), mdp.featureDim());
  out.returns.resize(static_cast<Eigen::Index>(features.size()));
  for (std::size_t i = 0; i < features.size(); ++i) {
    out.features.row(static_cast<Eigen::Index>(i)) = features[i].transpose();
    out.returns(static_cast<Eigen::Index>(i)) = trueReward.dot(features[i]);
  }
  return out;
}

UnlimitedDataResult analyzeUnlimitedData(const std::string& name, const Mdp& mdp, const SolvedEnvironment& solved,
                                         const Vector& trueReward, const UnlimitedDataOptions& options,
                                         LpSolver& solver) {
  const EpisodeSet episodes = enumerateEpisodes(mdp, trueReward, options.enumeration);
  const Eigen::Index d = mdp.featureDim();
  UnlimitedDataResult r;
  r.name = name;
  r.episodes = static_cast<int>(episodes.states.size());
  r.truncated = episodes.truncated;

  // Distinct feature counts, globally and per start.
  std::map<std::vector<double>, double> global;
  std::map<StateId, std::map<std::vector<double>, double>> byStart;
  for (std::size_t i = 0; i < episodes.states.size(); ++i) {
    const Vector phi = episodes.features.row(static_cast<Eigen::Index>(i)).transpose();
    global.emplace(key(phi), episodes.returns(static_cast<Eigen::Index>(i)));
    byStart[episodes.states[i].front()].emplace(key(phi), episodes.returns(static_cast<Eigen::Index>(i)));
  }
  const auto items = [d](const std::map<std::vector<double>, double>& m) {
    std::vector<std::pair<double, Vector>> out;
    for (const auto& [k, ret] : m) out.emplace_back(ret, Eigen::Map<const Vector>(k.data(), d));
    return out;
  };
  std::array<std::vector<Vector>, 4> raw;
  consecutiveLevelRows(items(global), raw[0]);
  for (const auto& [s, m] : byStart) {
    const double best = solved.optimal.values(s);
    const auto list = items(m);
    for (const auto& [ret, phiStar] : list) {
      if (ret < best - kReturnTie) continue;  // ξ* ∈ Ξ*(s)
      for (const auto& [other, phi] : list)
        if ((phi - phiStar).norm() > 0.0) raw[1].push_back(phiStar - phi);
    }
    consecutiveLevelRows(list, raw[2]);
  }
  for (const auto& path : episodes.states)
    for (int t = 0; t + 1 < static_cast<int>(path.size()); ++t) {
      const Vector v = estopRow(mdp, path, t, EStopHalt::Stay);
      if (trueReward.dot(v) > kReturnTie) raw[3].push_back(v);
    }
  const Rng root(options.seed);
  for (std::size_t k = 0; k < 4; ++k) {
    r.rawRows[k] = static_cast<int>(raw[k].size());
    r.rows[k] = irredundant(raw[k], d, solver);
    if (r.rows[k].rows() > 0 && (r.rows[k] * trueReward).minCoeff() < -tolerance::kConeImplication)
      r.trueRewardFeasible = false;
    Rng stream = root.child("unlimited-volume", {k});
    if (r.rows[k].rows() == 0) {
      r.volume[k].value = r.volume[k].lower = r.volume[k].upper = 1.0;
      r.volume[k].method = d == 3 ? VolumeMethod::ExactGirard : VolumeMethod::ExactArcs;
    } else {
      r.volume[k] = coneVolume(r.rows[k], solver, stream);
    }
  }
  constexpr double kVolumeSlack = 1e-12;
  for (std::size_t m = 0; m < 3; ++m) {
    RegionCheck& c = r.checks[m];
    c.inclusion = coneInside(r.rows[0], r.rows[m + 1], solver, &c.notImpliedRows);
    int open = 0;
    coneInside(r.rows[m + 1], r.rows[0], solver, &open);
    c.strict = open > 0;
    c.volumeStrict = r.volume[0].value < r.volume[m + 1].value - kVolumeSlack;
    c.assumption = c.strict && c.volumeStrict;
  }
  r.correctionInsideDemo = coneInside(r.rows[2], r.rows[1], solver);  // every demo row implied by H_correction
  const auto G = [&](UnlimitedRegion region) { return r.volume[static_cast<std::size_t>(region)].value; };
  r.figureOrder = G(UnlimitedRegion::Comparison) <= G(UnlimitedRegion::Correction) + kVolumeSlack &&
                  G(UnlimitedRegion::Correction) <= G(UnlimitedRegion::Demonstration) + kVolumeSlack &&
                  G(UnlimitedRegion::Demonstration) <= G(UnlimitedRegion::EStop) + kVolumeSlack;
  return r;
}

UnlimitedSuiteResult runUnlimitedSuite(const UnlimitedSuiteOptions& options) {
  if (options.layoutsPerK < 0 || options.threeColourLayouts < 0)
    throwInvalid("unlimited: layoutsPerK and threeColourLayouts must be non-negative");
  struct Case {
    std::string name;
    Mdp mdp;
    Vector w;
  };
  std::vector<Case> cases;
  const EnvironmentFamily two = makeTwoMdpExample();
  for (std::size_t k = 0; k < two.size(); ++k) cases.push_back({fmt::format("two-mdp MDP {}", k + 1), two.mdps[k], two.trueReward});
  const Rng root(options.analysis.seed);
  for (int k = 1; k <= 5; ++k) {
    std::vector<TwoColourLayout> all = enumerateTwoColourLayouts(k);
    Rng stream = root.child("unlimited-layouts", {static_cast<std::uint64_t>(k)});
    stream.shuffle(std::span<TwoColourLayout>(all));
    for (int i = 0; i < options.layoutsPerK && i < static_cast<int>(all.size()); ++i) {
      std::string red;
      for (std::size_t c = 0; c < 6; ++c) red += all[static_cast<std::size_t>(i)].red[c] ? 'R' : 'B';
      cases.push_back({fmt::format("2x3 k={} {} T={}", k, red, all[static_cast<std::size_t>(i)].terminal),
                       buildTwoColourMdp(all[static_cast<std::size_t>(i)]), twoColourTrueReward()});
    }
  }
  for (int i = 0; i < options.threeColourLayouts; ++i) {
    Rng stream = root.child("three-colour", {static_cast<std::uint64_t>(i)});
    std::array<int, 6> colours{};
    for (int& c : colours) c = static_cast<int>(stream.below(3));
    const int terminal = static_cast<int>(stream.below(6));
    Vector w(3);
    for (Eigen::Index j = 0; j < 3; ++j) w(j) = -std::abs(stream.normal());
    w /= w.norm();
    std::string name;
    for (const int c : colours) name += static_cast<char>('0' + c);
    cases.push_back({fmt::format("2x3 d=3 {} T={}", name, terminal), buildColourGridMdp(colours, terminal, 3), w});
  }
  UnlimitedSuiteResult result;
  result.options = options;
  result.mdps.resize(cases.size());
  parallelFor(cases.size(), options.threads, [&](std::size_t i) {
    const auto solver = makeDefaultLpSolver();
    const SolvedEnvironment solved = solveEnvironment(cases[i].mdp, cases[i].w);
    result.mdps[i] = analyzeUnlimitedData(cases[i].name, cases[i].mdp, solved, cases[i].w, options.analysis, *solver);
  });
  return result;
}

nlohmann::ordered_json toJson(const UnlimitedSuiteResult& result) {
  Json j;
  j["analysis"] = "unlimited";
  j["seed"] = result.options.analysis.seed;
  j["horizon"] = result.options.analysis.enumeration.horizon;
  Json mdps = Json::array();
  const char* checkNames[3] = {"demonstration", "correction", "estop"};
  for (const UnlimitedDataResult& r : result.mdps) {
    Json m;
    m["name"] = r.name;
    m["episodes"] = r.episodes;
    m["truncated_paths"] = r.truncated;
    m["true_reward_feasible"] = r.trueRewardFeasible;
    Json regions;
    for (std::size_t k = 0; k < 4; ++k)
      regions[std::string(toString(static_cast<UnlimitedRegion>(k)))] = {
          {"raw_rows", r.rawRows[k]},
          {"rows", analysis_detail::toJsonRows(r.rows[k])},
          {"G", analysis_detail::toJson(r.volume[k])}};
    m["regions"] = regions;
    Json checks;
    for (std::size_t k = 0; k < 3; ++k)
      checks[checkNames[k]] = {{"inclusion", r.checks[k].inclusion},
                               {"rows_not_implied", r.checks[k].notImpliedRows},
                               {"strict", r.checks[k].strict},
                               {"assumption", r.checks[k].assumption},
                               {"volume_strict", r.checks[k].volumeStrict}};
    m["checks"] = checks;
    m["correction_inside_demo"] = r.correctionInsideDemo;
    m["figure3_order"] = r.figureOrder;
    mdps.push_back(m);
  }
  j["mdps"] = mdps;
  return j;
}

std::string toCsv(const UnlimitedSuiteResult& result) {
  using analysis_detail::csvNumber;
  std::string out =
      "mdp,d,episodes,G_comparison,G_demo,G_correction,G_estop,incl_demo,incl_corr,incl_estop,strict_demo,"
      "strict_corr,strict_estop,assumption_demo,assumption_corr,assumption_estop,corr_in_demo,figure3_order\n";
  for (const UnlimitedDataResult& r : result.mdps) {
    out += fmt::format("{},{},{},{},{},{},{}", quotedCsvField(r.name), r.rows[0].cols(), r.episodes,
                       csvNumber(r.volume[0].value), csvNumber(r.volume[1].value), csvNumber(r.volume[2].value),
                       csvNumber(r.volume[3].value));
    for (const auto& c : r.checks) out += fmt::format(",{}", c.inclusion ? 1 : 0);
    for (const auto& c : r.checks) out += fmt::format(",{}", c.strict ? 1 : 0);
    for (const auto& c : r.checks) out += fmt::format(",{}", c.assumption ? 1 : 0);
    out += fmt::format(",{},{}\n", r.correctionInsideDemo ? 1 : 0, r.figureOrder ? 1 : 0);
  }
  return out;
}

}  // namespace hscot
