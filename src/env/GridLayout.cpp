#include "hscot/env/GridLayout.hpp"

#include "hscot/core/Error.hpp"

#include <algorithm>

namespace hscot {

GridLayout GridLayout::filled(int width, int height, Cell cell) {
  if (width < 1 || height < 1) throwInvalid("GridLayout: size {}×{} must be at least 1×1", width, height);
  GridLayout layout;
  layout.width = width;
  layout.height = height;
  layout.cells.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), cell);
  return layout;
}

void GridLayout::addOuterWall() {
  for (int x = 0; x < width; ++x) {
    set(x, 0, Cell::Wall);
    set(x, height - 1, Cell::Wall);
  }
  for (int y = 0; y < height; ++y) {
    set(0, y, Cell::Wall);
    set(width - 1, y, Cell::Wall);
  }
}

int GridLayout::count(Cell cell) const { return static_cast<int>(std::count(cells.begin(), cells.end(), cell)); }

void GridLayout::validate() const {
  if (width < 1 || height < 1) throwInvalid("GridLayout: size {}×{} must be at least 1×1", width, height);
  const auto n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  if (cells.size() != n) throwInvalid("GridLayout: {} cells, expected width·height = {}", cells.size(), n);
  if (!colors.empty() && colors.size() != n)
    throwInvalid("GridLayout: {} colours, expected none or width·height = {}", colors.size(), n);
  if (agent) {
    if (!contains(agent->x, agent->y))
      throwInvalid("GridLayout: agent at ({}, {}) is outside the {}×{} grid", agent->x, agent->y, width, height);
    if (agent->direction < 0 || agent->direction > 3)
      throwInvalid("GridLayout: agent direction {} is not one of 0..3", agent->direction);
    if (at(agent->x, agent->y) == Cell::Wall)
      throwInvalid("GridLayout: agent at ({}, {}) stands on a wall", agent->x, agent->y);
  }
}

}  // namespace hscot
