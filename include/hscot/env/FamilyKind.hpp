#pragma once
// Family kinds: the open set of ways to make an environment family (docs/environments/your-own.md). A kind declares
// its parameters and how to build a family from them; the registry's named configurations (env/Registry.hpp) are
// presets of a kind's parameters. Adding a kind is its own files plus one entry in familyKinds() (FamilyKind.cpp).
//
//   gridworld       the paper's GridWorld (env/GridWorld.hpp)
//   lavaworld       the paper's LavaMiniGrid (env/LavaWorld.hpp)
//   minigrid-lava   Minigrid's LavaGap and LavaCrossing (env/MinigridLava.hpp)
//   two-mdp         the paper's Fig. 4 example (env/TwoMdpExample.hpp)
//   feature-sparse-gridworld  GridWorld layouts that each draw a few of the d colours (env/FeatureSparseGridWorld.hpp)
//   blocked-gridworld         GridWorld layouts whose blocked colours are walls (env/BlockedGridWorld.hpp)
//   files           MDP JSON files, family files and layout texts (env/FamilyFiles.hpp)

#include "hscot/env/EnvironmentFamily.hpp"
#include "hscot/env/FamilyParameters.hpp"
#include "hscot/env/FamilySpec.hpp"

#include <nlohmann/json_fwd.hpp>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace hscot {

/// The most states, summed over the members, that a generated family may have (a bound on what a config can ask
/// to allocate).
inline constexpr double kMaxFamilyStates = 2e7;

struct FamilyKind {
  std::string name;
  std::string description;  ///< one line
  std::vector<ParameterSpec> parameters;
  bool seeded = true;       ///< the family depends on its seed (false: the seed is not recorded with it)
  /// Checks the parameters together (each is already in its range) and fills what the spec can know before the
  /// family is made: spec.dimension, spec.shape, and for files spec.files (paths resolved against `folder`). Throws
  /// std::invalid_argument naming the parameter.
  std::function<void(FamilySpec& spec, const std::filesystem::path& folder)> resolve;
  /// The family: members named "<spec.name>[i]", w* the kind's own (makeFamily applies the override). `members` > 0
  /// asks for the first `members` only: a generated kind makes just those, each exactly as in the whole family
  /// (member i of a K-layout family is drawn from its own stream ("layout", i), never from the members before it);
  /// a kind that has its members already (files, two-mdp) returns them all.
  std::function<EnvironmentFamily(const FamilySpec& spec, std::uint64_t seed, int members)> make;
  /// Tabular features (features = "state"): the positions a generated kind's states can take in any of its layouts,
  /// known before a member is made. Unset: the positions of the members' own states (memberStateFrame), for kinds
  /// that make every member whatever `members` asks (files, two-mdp).
  std::function<StateFrame(const FamilySpec& spec)> stateFrame;
};

/// Every kind, in the order `hscot env list` prints them.
[[nodiscard]] const std::vector<FamilyKind>& familyKinds();
/// The kind called `name`. Throws std::invalid_argument listing the known kinds.
[[nodiscard]] const FamilyKind& familyKind(std::string_view name);

/// A spec of `kind` with every parameter at its default, named `name` (not yet resolved).
[[nodiscard]] FamilySpec defaultFamilySpec(const FamilyKind& kind, std::string name);
/// Runs the kind's resolve step (relative paths against `folder`). Call after the last parameter is set.
void resolveFamilySpec(FamilySpec& spec, const std::filesystem::path& folder = {});

/// The positions of a spec's tabular features (FamilyKind::stateFrame, or the members' own). Throws
/// std::invalid_argument "features: ..." when the members share none.
[[nodiscard]] StateFrame familyStateFrame(const FamilySpec& spec);

/// The family of a resolved spec, generated from `seed`: the kind's family, with tabular features when spec.features
/// asks for them (env/StateFeatures.hpp), with spec.trueReward applied (it must
/// have d finite entries, not all zero) and family.spec = spec. `members` > 0 asks for the first `members` members
/// only (FamilyKind::make: a generated kind makes no other; the result may still hold more). Throws
/// std::invalid_argument.
[[nodiscard]] EnvironmentFamily makeFamily(const FamilySpec& spec, std::uint64_t seed, int members = 0);

/// How many of a K-layout family's members a generator makes when asked for `members` (0: all K).
[[nodiscard]] constexpr int membersToMake(int layouts, int members) {
  return members > 0 && members < layouts ? members : layouts;
}

/// The shape of a family already made: K and the largest S, A, successor list and γ of its members.
[[nodiscard]] FamilyShape familyShapeOf(const EnvironmentFamily& family);

/// The record of a family in a result file: {"name", "kind", "seed" (seeded kinds only), "parameters", "features"
/// (only when not "family", so that records of the kinds' own features keep their bytes), "true_reward" (the override or
/// null), and "files" [{source, digest}] for files, "members" [MDP JSON] for a family built in memory}: enough to
/// make the same family again, or to check it is the same.
[[nodiscard]] nlohmann::ordered_json familyRecordJson(const FamilySpec& spec, std::uint64_t seed,
                                                      const EnvironmentFamily* inMemory = nullptr);
/// The members of a family as MDP JSON documents, each with its layout when it has one (no w*, seed or name: the
/// record holds those): a family built in memory records them in its record; a result of a family read from files
/// records them beside the files' digests, so that the result can be read wherever the files are not.
[[nodiscard]] nlohmann::ordered_json familyMembersJson(const EnvironmentFamily& family);

/// Throws std::invalid_argument ("layouts: ... states in all ...") when `layouts` members of `statesPerLayout` states
/// exceed kMaxFamilyStates.
void requireFamilyStates(int layouts, double statesPerLayout);

/// The ParameterSpecs every grid kind shares, for the kinds' tables.
[[nodiscard]] ParameterSpec layoutsParameter(std::int64_t defaultCount = 50);
[[nodiscard]] ParameterSpec gammaParameter();
[[nodiscard]] ParameterSpec slipParameter();

}  // namespace hscot
