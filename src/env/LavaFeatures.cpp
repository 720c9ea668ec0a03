#include "hscot/env/LavaFeatures.hpp"

#include "hscot/core/Error.hpp"

#include <cstdlib>

namespace hscot {

std::vector<std::string> lavaFeatureNames() { return {"distance_to_goal", "on_lava", "adjacent_lava", "step"}; }

Vector lavaTrueReward() {
  Vector w(kLavaFeatureDim);
  w << -1.0, -8.0, -2.0, -0.05;
  return w / w.norm();
}

Matrix lavaCellFeatures(const GridLayout& layout) {
  layout.validate();
  if (layout.count(Cell::Goal) != 1)
    throwInvalid("lava features: the layout has {} goal cells, expected exactly 1", layout.count(Cell::Goal));
  int gx = 0;
  int gy = 0;
  for (int y = 0; y < layout.height; ++y)
    for (int x = 0; x < layout.width; ++x)
      if (layout.at(x, y) == Cell::Goal) {
        gx = x;
        gy = y;
      }
  Matrix features = Matrix::Zero(static_cast<Eigen::Index>(layout.cells.size()), kLavaFeatureDim);
  for (int y = 0; y < layout.height; ++y) {
    for (int x = 0; x < layout.width; ++x) {
      int adjacent = 0;
      for (int dir = 0; dir < 4; ++dir) {
        const int nx = x + kDirectionDx[dir];
        const int ny = y + kDirectionDy[dir];
        if (layout.contains(nx, ny) && layout.at(nx, ny) == Cell::Lava) ++adjacent;
      }
      auto row = features.row(layout.index(x, y));
      row(0) = std::abs(x - gx) + std::abs(y - gy);
      row(1) = layout.at(x, y) == Cell::Lava ? 1.0 : 0.0;
      row(2) = adjacent;
      row(3) = 1.0;
    }
  }
  return features;
}

}  // namespace hscot
