#include "hscot/env/PolicyText.hpp"

#include "hscot/core/Error.hpp"
#include "hscot/env/LayoutText.hpp"

#include <algorithm>
#include <map>

namespace hscot {
namespace {

std::string actionGlyph(const std::string& name, bool oriented, ActionId a) {
  static const std::map<std::string, std::string> kMoves = {{"up", "^"}, {"down", "v"}, {"left", "<"}, {"right", ">"}};
  static const std::map<std::string, std::string> kTurns = {{"left", "L"},   {"right", "R"}, {"forward", "F"},
                                                            {"pickup", "p"}, {"drop", "d"},  {"toggle", "t"},
                                                            {"done", "n"}};
  const auto& table = oriented ? kTurns : kMoves;
  if (const auto it = table.find(name); it != table.end()) return it->second;
  return std::to_string(a);
}

char terrainChar(const std::optional<GridLayout>& layout, int x, int y, bool oriented) {
  if (!layout || !layout->contains(x, y)) return '.';
  // Oriented pictures use letters for actions, so lava is drawn as '~' there.
  if (oriented && layout->at(x, y) == Cell::Lava) return '~';
  GridLayout one = GridLayout::filled(1, 1, layout->at(x, y));
  // A colour beyond 9 has no ASCII character: its cell is drawn as plain floor (the picture shows actions).
  if (!layout->colors.empty()) one.colors = {layout->colorAt(x, y) <= 9 ? layout->colorAt(x, y) : -1};
  return toAsciiLayout(one)[0];
}

}  // namespace

std::string renderOptimalPolicy(const Mdp& mdp, const ValueIterationResult& solution,
                                const std::optional<GridLayout>& layout) {
  if (!mdp.hasLabels()) throwInvalid("the MDP has no state labels, so it cannot be drawn as a grid");
  int width = layout ? layout->width : 0;
  int height = layout ? layout->height : 0;
  bool oriented = false;
  for (StateId s = 0; s < mdp.numStates(); ++s) {
    width = std::max(width, mdp.label(s).x + 1);
    height = std::max(height, mdp.label(s).y + 1);
    oriented = oriented || mdp.label(s).direction >= 0;
  }
  const int planes = oriented ? 4 : 1;
  constexpr double kMaxDrawnCells = 4e6;  // the labels place states on at most this many grid cells (planes included)
  if (static_cast<double>(width) * height * planes > kMaxDrawnCells)
    throwInvalid("the state labels span a {} × {} grid{}, more than {:.0f} cells to draw", width,
                 height, oriented ? " × 4 directions" : "", kMaxDrawnCells);
  // cells[plane][y][x]: the text of one cell; "#" where no state is.
  std::vector<std::vector<std::vector<std::string>>> cells(
      static_cast<std::size_t>(planes),
      std::vector<std::vector<std::string>>(static_cast<std::size_t>(height),
                                            std::vector<std::string>(static_cast<std::size_t>(width), "#")));
  std::size_t cellWidth = 1;
  for (StateId s = 0; s < mdp.numStates(); ++s) {
    const StateLabel& label = mdp.label(s);
    const int plane = oriented ? std::max(label.direction, 0) : 0;
    std::string text = oriented ? "" : std::string(1, terrainChar(layout, label.x, label.y, oriented));
    if (mdp.isTerminal(s)) {
      if (oriented) text = std::string(1, terrainChar(layout, label.x, label.y, oriented));
    } else {
      for (const ActionId a : solution.optimalActions.at(static_cast<std::size_t>(s)))
        text += actionGlyph(mdp.actionNames()[static_cast<std::size_t>(a)], oriented, a);
    }
    cells[static_cast<std::size_t>(plane)][static_cast<std::size_t>(label.y)][static_cast<std::size_t>(label.x)] = text;
    cellWidth = std::max(cellWidth, text.size());
  }

  std::string out = oriented ? "" : "cell character (layout format) then its optimal moves ^ v < >\n";
  constexpr const char* kFacing[4] = {"facing right (>)", "facing down (v)", "facing left (<)", "facing up (^)"};
  const std::size_t planeWidth = static_cast<std::size_t>(width) * (cellWidth + 1);
  if (oriented) {
    out += "F forward, L turn left, R turn right (p d t n: no-ops); ~ lava, G goal, # wall\n";
    for (int p = 0; p < planes; ++p) {
      std::string heading = kFacing[p];
      heading.resize(std::max(planeWidth, heading.size() + 1), ' ');
      out += heading + (p + 1 < planes ? "  " : "");
    }
    while (!out.empty() && out.back() == ' ') out.pop_back();
    out += '\n';
  }
  for (int y = 0; y < height; ++y) {
    std::string line;
    for (int p = 0; p < planes; ++p) {
      std::string block;
      for (int x = 0; x < width; ++x) {
        std::string text = cells[static_cast<std::size_t>(p)][static_cast<std::size_t>(y)][static_cast<std::size_t>(x)];
        text.resize(cellWidth, ' ');
        block += text + " ";
      }
      if (oriented) block.resize(std::max(planeWidth, std::string(kFacing[p]).size() + 1), ' ');
      line += block + (p + 1 < planes ? "  " : "");
    }
    while (!line.empty() && line.back() == ' ') line.pop_back();
    out += line + '\n';
  }
  return out;
}

}  // namespace hscot
