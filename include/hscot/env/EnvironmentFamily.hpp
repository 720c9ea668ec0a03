#pragma once
// EnvironmentFamily: K MDPs that share one linear reward w* but differ in layout and dynamics.

#include "hscot/core/Types.hpp"
#include "hscot/env/GridLayout.hpp"
#include "hscot/mdp/Mdp.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace hscot {

struct EnvironmentFamily {
  std::string name;                ///< registry name or family kind, e.g. "gridworld"
  std::uint64_t seed = 0;          ///< root seed the family was generated from
  Vector trueReward;               ///< w*, shared by every member
  std::vector<Mdp> mdps;           ///< the K members
  std::vector<GridLayout> layouts;  ///< the layout of each member (grid families), same order as mdps

  [[nodiscard]] std::size_t size() const { return mdps.size(); }
};

}  // namespace hscot
