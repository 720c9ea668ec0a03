#pragma once
// The four lava features of the paper's LavaMiniGrid (d = 4), shared by LavaWorld and Minigrid Lava:
//   φ(x, y) = [ |x − gx| + |y − gy|,            distance to the goal (Manhattan)
//               1[(x, y) is lava],              on lava
//               #{4-neighbours in the grid that are lava},
//               1 ]                             constant step cost
// and the paper's true reward w* = [−1, −8, −2, −0.05] / ‖·‖₂.

#include "hscot/core/Types.hpp"
#include "hscot/env/GridLayout.hpp"

#include <string>
#include <vector>

namespace hscot {

inline constexpr int kLavaFeatureDim = 4;

/// Names of the four features, in order.
[[nodiscard]] std::vector<std::string> lavaFeatureNames();
/// w* = [−1, −8, −2, −0.05] / ‖[−1, −8, −2, −0.05]‖₂.
[[nodiscard]] Vector lavaTrueReward();
/// Features of every cell (width·height × 4, row y·width + x). The layout must have exactly one Goal cell.
[[nodiscard]] Matrix lavaCellFeatures(const GridLayout& layout);

}  // namespace hscot
