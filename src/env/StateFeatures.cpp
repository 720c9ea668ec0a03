// Tabular features: one indicator per state of a space the members share (include/hscot/env/StateFeatures.hpp).

#include "hscot/env/StateFeatures.hpp"

#include "hscot/core/Error.hpp"
#include "hscot/core/NamedEntries.hpp"
#include "hscot/env/EnvironmentFamily.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <map>

namespace hscot {
namespace state_features {

constexpr FeatureKindEntry kFeatureKinds[] = {
    {FeatureKind::Family, "family", "the family's own features (colours, the lava features, the files' features)"},
    {FeatureKind::State, "state", "one indicator per state: φ(s) = e_s over the states the members share"},
};

/// A position as a sort key: row-major (y, then x), then direction (−1, none, first).
using PositionKey = std::array<int, 3>;
PositionKey keyOf(const StateLabel& label) { return {label.y, label.x, label.direction}; }

std::string positionName(const StateLabel& label) {
  return label.direction < 0 ? fmt::format("x{}y{}", label.x, label.y)
                             : fmt::format("x{}y{}d{}", label.x, label.y, label.direction);
}

}  // namespace state_features

std::span<const FeatureKindEntry> featureKinds() { return state_features::kFeatureKinds; }

std::string_view featureKindName(FeatureKind kind) {
  for (const FeatureKindEntry& entry : featureKinds())
    if (entry.kind == kind) return entry.name;
  return "?";
}

FeatureKind featureKindFromName(std::string_view name) {
  if (const FeatureKindEntry* entry = findNamed(featureKinds(), name)) return entry->kind;
  throwInvalid("features: unknown feature kind '{}' (known: {})", name, joinNames(featureKinds()));
}

StateFrame gridStateFrame(int width, int height, int ring, bool oriented) {
  StateFrame frame;
  for (int y = ring; y < height - ring; ++y)
    for (int x = ring; x < width - ring; ++x) {
      if (!oriented) frame.positions.push_back({x, y, -1});
      else
        for (int direction = 0; direction < 4; ++direction) frame.positions.push_back({x, y, direction});
    }
  return frame;
}

StateFrame memberStateFrame(std::span<const Mdp> mdps) {
  StateFrame frame;
  if (mdps.empty()) return frame;
  const bool labelled = mdps.front().hasLabels();
  for (std::size_t k = 0; k < mdps.size(); ++k)
    if (mdps[k].hasLabels() != labelled)
      throwInvalid("features: \"state\" needs every member's states placed the same way, but member {} {} state "
                   "labels and member 0 {}", k, labelled ? "has no" : "has", labelled ? "has" : "has none");
  if (!labelled) {
    frame.states = mdps.front().numStates();
    for (std::size_t k = 1; k < mdps.size(); ++k)
      if (mdps[k].numStates() != frame.states)
        throwInvalid("features: \"state\" matches unlabelled members' states by index, but member {} has {} states "
                     "and member 0 has {}", k, mdps[k].numStates(), frame.states);
    return frame;
  }
  std::map<state_features::PositionKey, StateLabel> positions;
  for (const Mdp& mdp : mdps)
    for (StateId s = 0; s < mdp.numStates(); ++s) positions.emplace(state_features::keyOf(mdp.label(s)), mdp.label(s));
  for (const auto& [key, label] : positions) frame.positions.push_back(label);
  return frame;
}

EnvironmentFamily withStateFeatures(const EnvironmentFamily& family, const StateFrame& frame, bool keepReward) {
  const int d = frame.dimension();
  if (d < 1) throwInvalid("features: \"state\": the family has no states");
  std::map<state_features::PositionKey, int> indexOf;
  for (std::size_t j = 0; j < frame.positions.size(); ++j)
    indexOf.emplace(state_features::keyOf(frame.positions[j]), static_cast<int>(j));
  std::vector<std::string> names;
  names.reserve(static_cast<std::size_t>(d));
  for (int j = 0; j < d; ++j)
    names.push_back(frame.positions.empty() ? fmt::format("s{}", j)
                                            : state_features::positionName(frame.positions[static_cast<std::size_t>(j)]));

  EnvironmentFamily out = family;
  Vector reward = Vector::Zero(d);
  std::vector<char> rewarded(static_cast<std::size_t>(d), 0);
  for (std::size_t k = 0; k < family.size(); ++k) {
    const Mdp& mdp = family.mdps[k];
    MdpSpec spec = mdp.spec();
    spec.features = Matrix::Zero(mdp.numStates(), d);
    spec.featureNames = names;
    std::vector<char> taken(static_cast<std::size_t>(d), 0);
    for (StateId s = 0; s < mdp.numStates(); ++s) {
      int j = s;
      if (!frame.positions.empty()) {
        if (!mdp.hasLabels()) throwInvalid("features: \"state\": member {} has no state labels", k);
        const auto found = indexOf.find(state_features::keyOf(mdp.label(s)));
        if (found == indexOf.end())
          throwInvalid("features: \"state\": state {} of member {} is at {}, outside the family's {} positions", s, k,
                       state_features::positionName(mdp.label(s)), d);
        j = found->second;
      } else if (mdp.numStates() != d) {
        throwInvalid("features: \"state\": member {} has {} states, expected {}", k, mdp.numStates(), d);
      }
      if (taken[static_cast<std::size_t>(j)] != 0)
        throwInvalid("features: \"state\": two states of member {} are at {}", k, names[static_cast<std::size_t>(j)]);
      taken[static_cast<std::size_t>(j)] = 1;
      spec.features(s, j) = 1.0;
      if (keepReward && rewarded[static_cast<std::size_t>(j)] == 0) {
        reward(j) = mdp.features().row(s).dot(family.trueReward);
        rewarded[static_cast<std::size_t>(j)] = 1;
      }
    }
    out.mdps[k] = Mdp(std::move(spec));
  }
  if (!keepReward) {
    out.trueReward = Vector();
    return out;
  }
  const double norm = reward.norm();
  if (!(norm > 0.0))
    throwInvalid("features: \"state\": the family's reward is 0 in every state, so it gives no tabular w* (give "
                 "true_reward)");
  out.trueReward = reward * (family.trueReward.norm() / norm);
  return out;
}

}  // namespace hscot
