#include "hscot/env/MemoryFamily.hpp"

#include "hscot/core/Error.hpp"
#include "hscot/core/FolderName.hpp"

namespace hscot {

EnvironmentFamily familyFromMdps(const std::vector<Mdp>& mdps, const Vector& trueReward, const std::string& name,
                                 FeatureKind features) {
  if (mdps.empty()) throwInvalid("from_mdps: no MDPs");
  requireFamilyName(name, "from_mdps");
  const Mdp& first = mdps.front();
  for (std::size_t i = 1; i < mdps.size(); ++i) {
    if (mdps[i].featureDim() != first.featureDim())
      throwInvalid("from_mdps: mdps[{}] has d = {} features, expected {} like mdps[0]", i, mdps[i].featureDim(),
                   first.featureDim());
    if (mdps[i].gamma() != first.gamma())
      throwInvalid("from_mdps: mdps[{}] has gamma = {}, expected {} like mdps[0]", i, mdps[i].gamma(), first.gamma());
  }
  if (trueReward.size() != first.featureDim())
    throwInvalid("from_mdps: true_reward has {} entries, expected d = {}", trueReward.size(), first.featureDim());
  if (const std::string problem = trueRewardProblem(trueReward); !problem.empty())
    throwInvalid("from_mdps: true_reward: {}", problem);
  EnvironmentFamily family;
  family.name = name;
  family.trueReward = trueReward;
  family.mdps = mdps;
  family.spec.name = name;
  family.spec.kind = "mdps";
  family.spec.trueReward = trueReward;
  family.spec.dimension = first.featureDim();
  if (features == FeatureKind::State) {
    family = withStateFeatures(family, memberStateFrame(family.mdps));
    family.spec.features = features;
    family.spec.trueReward = family.trueReward;
    family.spec.dimension = static_cast<int>(family.trueReward.size());
  }
  return family;
}

}  // namespace hscot
