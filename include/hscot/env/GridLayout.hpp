#pragma once
// GridLayout: the cells of a 2-D grid world, the common picture behind GridWorld, LavaWorld and Minigrid Lava.
// Coordinates are (x, y) = (column, row) with the origin at the top left, as in Minigrid; cell (x, y) is stored at
// index y·width + x.

#include <optional>
#include <string>
#include <vector>

namespace hscot {

enum class Cell : char {
  Floor,  ///< walkable
  Wall,   ///< blocks movement; not a state
  Lava,   ///< lava (a penalised cell in LavaWorld, an absorbing terminal in Minigrid)
  Goal,   ///< an absorbing terminal (the goal; GridWorld's single terminal cell)
};

/// Where the agent starts, and which way it faces (0 right, 1 down, 2 left, 3 up; Minigrid's convention).
struct AgentPose {
  int x = 0;
  int y = 0;
  int direction = 0;
  bool operator==(const AgentPose&) const = default;
};

struct GridLayout {
  int width = 0;
  int height = 0;
  std::vector<Cell> cells;         ///< width·height cells, row-major
  std::vector<int> colors;         ///< empty, or a colour index per cell (GridWorld); -1 = none
  std::optional<AgentPose> agent;  ///< Minigrid's fixed start, when the world has one

  /// An all-floor grid.
  static GridLayout filled(int width, int height, Cell cell = Cell::Floor);

  [[nodiscard]] bool contains(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
  [[nodiscard]] int index(int x, int y) const { return y * width + x; }
  [[nodiscard]] Cell at(int x, int y) const { return cells[static_cast<std::size_t>(index(x, y))]; }
  void set(int x, int y, Cell cell) { cells[static_cast<std::size_t>(index(x, y))] = cell; }
  [[nodiscard]] int colorAt(int x, int y) const {
    return colors.empty() ? -1 : colors[static_cast<std::size_t>(index(x, y))];
  }
  /// Surrounds the grid with a ring of walls (Minigrid's wall_rect(0, 0, w, h)).
  void addOuterWall();
  /// Number of cells of the given kind.
  [[nodiscard]] int count(Cell cell) const;
  /// Throws std::invalid_argument if the sizes are inconsistent or the agent is off the grid.
  void validate() const;

  bool operator==(const GridLayout&) const = default;
};

/// The four grid directions in Minigrid order: 0 right (+x), 1 down (+y), 2 left (−x), 3 up (−y).
inline constexpr int kDirectionDx[4] = {1, 0, -1, 0};
inline constexpr int kDirectionDy[4] = {0, 1, 0, -1};

}  // namespace hscot
