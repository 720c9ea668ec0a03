#pragma once
// EnvironmentFamily: K MDPs that share one linear reward w* but differ in layout and dynamics.

#include "hscot/core/Types.hpp"
#include "hscot/env/FamilySpec.hpp"
#include "hscot/env/GridLayout.hpp"
#include "hscot/mdp/Mdp.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace hscot {

struct EnvironmentFamily {
  std::string name;                ///< registry name, family kind or the user's name, e.g. "gridworld"
  std::uint64_t seed = 0;          ///< root seed the family was generated from
  Vector trueReward;               ///< w*, shared by every member
  std::vector<Mdp> mdps;           ///< the K members
  /// The layout of each member (same order as mdps), or empty when no member has one. A member without a layout
  /// (in a family read from files) has an empty GridLayout (width 0).
  std::vector<GridLayout> layouts;
  FamilySpec spec;                 ///< how the family was made (env/FamilyKind.hpp)

  [[nodiscard]] std::size_t size() const { return mdps.size(); }
};

}  // namespace hscot
