#include "hscot/env/FamilyKind.hpp"

#include "hscot/core/Error.hpp"
#include "hscot/env/BlockedGridWorld.hpp"
#include "hscot/env/FamilyFiles.hpp"
#include "hscot/env/FeatureSparseGridWorld.hpp"
#include "hscot/env/GridWorld.hpp"
#include "hscot/env/LavaWorld.hpp"
#include "hscot/env/MdpJson.hpp"
#include "hscot/env/MinigridLava.hpp"
#include "hscot/env/TwoMdpExample.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

namespace hscot {

const std::vector<FamilyKind>& familyKinds() {
  static const std::vector<FamilyKind> kinds{gridWorldFamilyKind(), lavaWorldFamilyKind(), minigridLavaFamilyKind(),
                                             twoMdpFamilyKind(), featureSparseGridWorldFamilyKind(),
                                             blockedGridWorldFamilyKind(), filesFamilyKind()};
  return kinds;
}

const FamilyKind& familyKind(std::string_view name) {
  for (const FamilyKind& kind : familyKinds())
    if (kind.name == name) return kind;
  std::string known;
  for (const FamilyKind& kind : familyKinds()) known += (known.empty() ? "" : ", ") + kind.name;
  throwInvalid("unknown family kind '{}' (known: {})", name, known);
}

FamilySpec defaultFamilySpec(const FamilyKind& kind, std::string name) {
  FamilySpec spec;
  spec.name = std::move(name);
  spec.kind = kind.name;
  spec.parameters = FamilyParameters(kind.parameters);
  return spec;
}

void resolveFamilySpec(FamilySpec& spec, const std::filesystem::path& folder) {
  const FamilyKind& kind = familyKind(spec.kind);
  spec.files.clear();
  spec.dimension = 0;
  if (spec.trueReward)
    if (const std::string problem = trueRewardProblem(*spec.trueReward); !problem.empty())
      throwInvalid("true_reward: {}", problem);
  spec.shape = {};
  if (kind.resolve) kind.resolve(spec, folder);
  if (spec.features == FeatureKind::State) spec.dimension = familyStateFrame(spec).dimension();
  if (spec.trueReward && spec.dimension > 0 && spec.trueReward->size() != spec.dimension)
    throwInvalid("true_reward: {} entries, expected d = {} (the family's feature dimension)", spec.trueReward->size(),
                 spec.dimension);
}

StateFrame familyStateFrame(const FamilySpec& spec) {
  const FamilyKind& kind = familyKind(spec.kind);
  if (kind.stateFrame) return kind.stateFrame(spec);
  if (kind.seeded)
    throwInvalid("features: the family kind '{}' declares no states its layouts share, so it has no \"state\" features",
                 kind.name);
  return memberStateFrame(kind.make(spec, 0, 0).mdps);  // an unseeded kind makes every member
}

EnvironmentFamily makeFamily(const FamilySpec& spec, std::uint64_t seed, int members) {
  if (spec.kind == "mdps") throwInvalid("family '{}' was built in memory and cannot be made again from its spec", spec.name);
  const FamilyKind& kind = familyKind(spec.kind);
  EnvironmentFamily family = kind.make(spec, seed, members);
  if (spec.features == FeatureKind::State)
    family = withStateFeatures(family, kind.stateFrame ? kind.stateFrame(spec) : memberStateFrame(family.mdps),
                               !spec.trueReward.has_value());
  family.name = spec.name;
  family.seed = seed;
  family.spec = spec;
  if (spec.trueReward) {
    const Vector& w = *spec.trueReward;
    if (family.size() > 0 && w.size() != family.mdps.front().featureDim())
      throwInvalid("true_reward: {} entries, expected d = {} (the family's feature dimension)", w.size(),
                   family.mdps.front().featureDim());
    if (const std::string problem = trueRewardProblem(w); !problem.empty()) throwInvalid("true_reward: {}", problem);
    family.trueReward = w;
  }
  return family;
}

nlohmann::ordered_json familyRecordJson(const FamilySpec& spec, std::uint64_t seed, const EnvironmentFamily* inMemory) {
  nlohmann::ordered_json out;
  out["name"] = spec.name;
  out["kind"] = spec.kind;
  if (spec.kind != "mdps" && familyKind(spec.kind).seeded) out["seed"] = seed;
  out["parameters"] = spec.parameters.toJson();
  if (spec.features != FeatureKind::Family) out["features"] = std::string(featureKindName(spec.features));
  if (spec.trueReward) {
    nlohmann::ordered_json w = nlohmann::ordered_json::array();
    for (Eigen::Index i = 0; i < spec.trueReward->size(); ++i) w.push_back((*spec.trueReward)(i));
    out["true_reward"] = std::move(w);
  } else {
    out["true_reward"] = nullptr;
  }
  if (spec.kind == "files") {
    nlohmann::ordered_json files = nlohmann::ordered_json::array();
    for (const FamilyFile& file : spec.files) files.push_back({{"source", file.source}, {"digest", file.digest}});
    out["files"] = std::move(files);
  }
  if (spec.kind == "mdps" && inMemory != nullptr) out["members"] = familyMembersJson(*inMemory);
  return out;
}

nlohmann::ordered_json familyMembersJson(const EnvironmentFamily& family) {
  nlohmann::ordered_json members = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < family.size(); ++i) {
    MdpDocument document{family.mdps[i], std::nullopt, std::nullopt, std::nullopt, std::nullopt, std::nullopt};
    if (i < family.layouts.size() && family.layouts[i].width > 0) document.layout = family.layouts[i];
    members.push_back(toJson(document));
  }
  return members;
}

std::string trueRewardProblem(const Vector& w) {
  if (w.size() == 0) return "is empty";
  for (Eigen::Index i = 0; i < w.size(); ++i)
    if (!std::isfinite(w(i))) return fmt::format("entry {} is not a finite number", i);
  if (w.cwiseAbs().maxCoeff() == 0.0) return "is all zeros: no reward direction";
  return {};
}

FamilyShape familyShapeOf(const EnvironmentFamily& family) {
  FamilyShape shape;
  shape.members = static_cast<int>(family.size());
  for (const Mdp& mdp : family.mdps) {
    shape.states = std::max(shape.states, mdp.numStates());
    shape.actions = std::max(shape.actions, mdp.numActions());
    shape.gamma = std::max(shape.gamma, mdp.gamma());
    for (StateId s = 0; s < mdp.numStates(); ++s)
      for (ActionId a = 0; a < mdp.numActions(); ++a)
        shape.successors = std::max(shape.successors, static_cast<int>(mdp.transitions(s, a).size()));
  }
  return shape;
}

std::string contentDigest(std::string_view bytes) {
  std::uint64_t hash = 14695981039346656037ULL;
  for (const char c : bytes) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 1099511628211ULL;
  }
  return fmt::format("{:016x}", hash);
}

void requireFamilyStates(int layouts, double statesPerLayout) {
  const double states = statesPerLayout * layouts;
  if (states > kMaxFamilyStates)
    throwInvalid("layouts: {} layouts of {} states is {} states in all, more than the {} hscot builds", layouts,
                 statesPerLayout, states, kMaxFamilyStates);
}

ParameterSpec layoutsParameter(std::int64_t defaultCount) {
  return {"layouts", defaultCount, "number of layouts K (the family's members)", 1, 100'000, {}};
}

ParameterSpec gammaParameter() { return {"gamma", 0.99, "discount γ", 0, 1, {}, true}; }

ParameterSpec slipParameter() {
  return {"slip", 0.0, "probability of each perpendicular move (0: deterministic)", 0, 0.5, {}, true};
}

}  // namespace hscot
