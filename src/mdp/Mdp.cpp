#include "hscot/mdp/Mdp.hpp"

#include "hscot/core/Error.hpp"
#include "hscot/core/Tolerances.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

namespace hscot {
namespace {

std::string mdpPlace(const MdpSpec& spec) { return spec.name.empty() ? "Mdp" : fmt::format("Mdp '{}'", spec.name); }

void fillDefaultNames(std::vector<std::string>& names, std::size_t count, const char* prefix) {
  if (!names.empty()) return;
  names.reserve(count);
  for (std::size_t i = 0; i < count; ++i) names.push_back(fmt::format("{}{}", prefix, i));
}

}  // namespace

Mdp::Mdp(MdpSpec spec) : spec_(std::move(spec)) {
  const std::string place = mdpPlace(spec_);
  const int S = spec_.numStates;
  const int A = spec_.numActions;
  if (S < 1) throwInvalid("{}: numStates must be at least 1, got {}", place, S);
  if (A < 1) throwInvalid("{}: numActions must be at least 1, got {}", place, A);
  if (!(spec_.gamma >= 0.0 && spec_.gamma < 1.0)) throwInvalid("{}: gamma must be in [0, 1), got {}", place, spec_.gamma);

  const auto expectedLists = static_cast<std::size_t>(S) * static_cast<std::size_t>(A);
  if (spec_.transitions.size() != expectedLists)
    throwInvalid("{}: transitions has {} lists, expected S·A = {}·{} = {}", place, spec_.transitions.size(), S, A,
                 expectedLists);

  if (spec_.features.rows() != S)
    throwInvalid("{}: features has {} rows, expected S = {}", place, spec_.features.rows(), S);
  if (spec_.features.cols() < 1) throwInvalid("{}: features must have at least one column, got 0", place);
  for (Eigen::Index s = 0; s < spec_.features.rows(); ++s)
    for (Eigen::Index k = 0; k < spec_.features.cols(); ++k)
      if (!std::isfinite(spec_.features(s, k)))
        throwInvalid("{}: feature {} of state {} is {}, expected a finite number", place, k, s, spec_.features(s, k));

  fillDefaultNames(spec_.actionNames, static_cast<std::size_t>(A), "a");
  fillDefaultNames(spec_.featureNames, static_cast<std::size_t>(spec_.features.cols()), "f");
  if (spec_.actionNames.size() != static_cast<std::size_t>(A))
    throwInvalid("{}: {} action names, expected A = {}", place, spec_.actionNames.size(), A);
  if (spec_.featureNames.size() != static_cast<std::size_t>(spec_.features.cols()))
    throwInvalid("{}: {} feature names, expected d = {}", place, spec_.featureNames.size(), spec_.features.cols());

  terminal_.assign(static_cast<std::size_t>(S), 0);
  for (const StateId t : spec_.terminals) {
    if (t < 0 || t >= S) throwInvalid("{}: terminal state {} is out of range [0, {})", place, t, S);
    if (terminal_[static_cast<std::size_t>(t)] != 0) throwInvalid("{}: terminal state {} is listed twice", place, t);
    terminal_[static_cast<std::size_t>(t)] = 1;
  }
  std::sort(spec_.terminals.begin(), spec_.terminals.end());
  if (static_cast<int>(spec_.terminals.size()) == S) throwInvalid("{}: every one of the {} states is terminal", place, S);

  std::vector<int> seen(static_cast<std::size_t>(S), -1);
  for (StateId s = 0; s < S; ++s) {
    for (ActionId a = 0; a < A; ++a) {
      const auto& list = spec_.transitions[static_cast<std::size_t>(s) * static_cast<std::size_t>(A) +
                                           static_cast<std::size_t>(a)];
      if (list.empty()) throwInvalid("{}: state {} action {} has no successors", place, s, a);
      double sum = 0.0;
      const int marker = s * A + a;
      for (const Transition& tr : list) {
        if (tr.next < 0 || tr.next >= S)
          throwInvalid("{}: state {} action {} has successor {} out of range [0, {})", place, s, a, tr.next, S);
        if (!(tr.probability >= 0.0 && tr.probability <= 1.0))
          throwInvalid("{}: state {} action {} → {} has probability {}, expected a number in [0, 1]", place, s, a,
                       tr.next, tr.probability);
        if (seen[static_cast<std::size_t>(tr.next)] == marker)
          throwInvalid("{}: state {} action {} lists successor {} twice", place, s, a, tr.next);
        seen[static_cast<std::size_t>(tr.next)] = marker;
        sum += tr.probability;
      }
      if (std::abs(sum - 1.0) > tolerance::kProbabilitySum)
        throwInvalid("{}: transition probabilities of state {} action {} sum to {:.12g}, expected 1", place, s, a, sum);
      if (isTerminal(s) && !(list.size() == 1 && list[0].next == s))
        throwInvalid("{}: state {} is terminal, so action {} must be a self-loop with probability 1", place, s, a);
    }
  }

  if (spec_.startDistribution.size() == 0) {
    spec_.startDistribution = Vector::Zero(S);
    const double mass = 1.0 / static_cast<double>(numNonTerminal());
    for (StateId s = 0; s < S; ++s)
      if (!isTerminal(s)) spec_.startDistribution(s) = mass;
  } else {
    if (spec_.startDistribution.size() != S)
      throwInvalid("{}: start distribution has {} entries, expected S = {}", place, spec_.startDistribution.size(), S);
    double sum = 0.0;
    for (StateId s = 0; s < S; ++s) {
      const double p = spec_.startDistribution(s);
      if (!(p >= 0.0 && p <= 1.0))
        throwInvalid("{}: start probability of state {} is {}, expected a number in [0, 1]", place, s, p);
      sum += p;
    }
    if (std::abs(sum - 1.0) > tolerance::kProbabilitySum)
      throwInvalid("{}: start distribution sums to {:.12g}, expected 1", place, sum);
  }

  if (!spec_.labels.empty() && spec_.labels.size() != static_cast<std::size_t>(S))
    throwInvalid("{}: {} state labels, expected none or S = {}", place, spec_.labels.size(), S);
  for (std::size_t s = 0; s < spec_.labels.size(); ++s) {
    const StateLabel& label = spec_.labels[s];
    if (label.x < 0 || label.y < 0 || label.x > kMaxLabelCoordinate || label.y > kMaxLabelCoordinate)
      throwInvalid("{}: the label of state {} is at ({}, {}), expected 0 ≤ x, y ≤ {}", place, s, label.x, label.y,
                   kMaxLabelCoordinate);
    if (label.direction < -1 || label.direction > 3)
      throwInvalid("{}: the label of state {} faces direction {}, expected −1 (none) or 0..3", place, s,
                   label.direction);
  }

  if (!spec_.kinds.empty() && spec_.kinds.size() != static_cast<std::size_t>(S))
    throwInvalid("{}: {} state kinds, expected none or S = {}", place, spec_.kinds.size(), S);
  for (std::size_t s = 0; s < spec_.kinds.size(); ++s) {
    const StateKind kind = spec_.kinds[s];
    const bool terminal = terminal_[s] != 0;
    if ((kind == StateKind::Goal || kind == StateKind::Failure) && !terminal)
      throwInvalid("{}: state {} is a {} but not terminal (goals and failures end the episode)", place, s,
                   toString(kind));
    if ((kind == StateKind::Floor || kind == StateKind::Hazard) && terminal)
      throwInvalid("{}: state {} is terminal but its kind is {} (a terminal is a goal, a failure or unspecified)",
                   place, s, toString(kind));
  }
}

namespace {
constexpr std::array<std::pair<StateKind, std::string_view>, 5> kStateKindNames{{{StateKind::Unspecified, "unspecified"},
                                                                                 {StateKind::Floor, "floor"},
                                                                                 {StateKind::Goal, "goal"},
                                                                                 {StateKind::Failure, "failure"},
                                                                                 {StateKind::Hazard, "hazard"}}};
}  // namespace

std::string_view toString(StateKind kind) {
  for (const auto& [k, name] : kStateKindNames)
    if (k == kind) return name;
  return "unknown";
}

std::optional<StateKind> stateKindFromString(std::string_view name) {
  for (const auto& [k, text] : kStateKindNames)
    if (text == name) return k;
  return std::nullopt;
}

std::string stateKindNames() {
  std::string out;
  for (const auto& [k, name] : kStateKindNames) {
    if (k == StateKind::Unspecified) continue;
    if (!out.empty()) out += ", ";
    out += name;
  }
  return out;
}

Vector Mdp::stateRewards(const Vector& w) const {
  requireRewardWeights(*this, w, "Mdp::stateRewards");
  Vector rewards = spec_.features * w;
  // Finite features and weights can still overflow (|φ| near 1e308): every solver downstream would then report
  // infinities as converged values, so the overflow is an error here, where every reward is computed.
  for (Eigen::Index s = 0; s < rewards.size(); ++s)
    if (!std::isfinite(rewards(s)))
      throwInvalid("{}: the reward Φw of state {} is {} (features times weights overflow a double; scale them down)",
                   spec_.name.empty() ? std::string("Mdp") : spec_.name, s, rewards(s));
  return rewards;
}

bool Mdp::operator==(const Mdp& other) const {
  const MdpSpec& a = spec_;
  const MdpSpec& b = other.spec_;
  // Eigen's == needs equal sizes (it asserts, or reads out of bounds in a release build): compare the shapes first.
  const auto sameShape = [](const auto& x, const auto& y) { return x.rows() == y.rows() && x.cols() == y.cols(); };
  return a.name == b.name && a.numStates == b.numStates && a.numActions == b.numActions &&
         a.actionNames == b.actionNames && a.transitions == b.transitions && sameShape(a.features, b.features) &&
         a.features == b.features && sameShape(a.startDistribution, b.startDistribution) &&
         a.featureNames == b.featureNames && a.gamma == b.gamma && a.terminals == b.terminals &&
         a.startDistribution == b.startDistribution && a.labels == b.labels && a.kinds == b.kinds;
}

void requireRewardWeights(const Mdp& mdp, const Vector& w, std::string_view what) {
  if (w.size() != mdp.featureDim())
    throwInvalid("{}: reward weights have {} entries, expected d = {}", what, w.size(), mdp.featureDim());
  for (Eigen::Index k = 0; k < w.size(); ++k)
    if (!std::isfinite(w(k))) throwInvalid("{}: reward weight {} is {}, expected a finite number", what, k, w(k));
}

Mdp withDiscount(const Mdp& mdp, double gamma) {
  MdpSpec spec = mdp.spec();
  spec.gamma = gamma;
  return Mdp(std::move(spec));
}

std::string mdpPrefix(const Mdp& mdp) { return mdp.name().empty() ? "" : fmt::format("Mdp '{}': ", mdp.name()); }

}  // namespace hscot
