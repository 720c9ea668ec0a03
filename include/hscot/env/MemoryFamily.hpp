#pragma once
// A family of MDPs built in memory (Python's EnvironmentFamily.from_mdps), and the same family made again from the
// members a result file records of it (results/ResultConfig.hpp): kind "mdps", no generator, no seed.

#include "hscot/env/EnvironmentFamily.hpp"

#include <string>
#include <vector>

namespace hscot {

/// The family of `mdps` with true reward w* = trueReward, named `name` (it names results folders: no '/' or '\\').
/// Throws std::invalid_argument for no MDPs, members of different d or γ, or a w* of the wrong size, non-finite or
/// all zero. With features = State the members get tabular features over the positions their states occupy and w*
/// becomes trueReward's reward in that space (env/StateFeatures.hpp); trueReward is in the members' own features.
[[nodiscard]] EnvironmentFamily familyFromMdps(const std::vector<Mdp>& mdps, const Vector& trueReward,
                                               const std::string& name, FeatureKind features = FeatureKind::Family);

}  // namespace hscot
