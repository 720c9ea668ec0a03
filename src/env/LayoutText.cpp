#include "hscot/env/LayoutText.hpp"

#include "hscot/core/Error.hpp"

#include <algorithm>

namespace hscot {
namespace {

constexpr char kAgentAscii[4] = {'>', 'v', '<', '^'};
constexpr char kAgentMinigrid[4] = {'>', 'V', '<', '^'};

std::vector<std::string_view> splitLines(std::string_view text) {
  std::vector<std::string_view> lines;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = text.find('\n', start);
    std::string_view line = text.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lines.push_back(line);
    if (end == std::string_view::npos) break;
    start = end + 1;
  }
  // Trailing empty lines carry no row.
  while (!lines.empty() && lines.back().find_first_not_of(" \t") == std::string_view::npos) lines.pop_back();
  return lines;
}

}  // namespace

GridLayout parseAsciiLayout(std::string_view text) {
  std::vector<std::string_view> lines = splitLines(text);
  for (auto& line : lines)
    while (!line.empty() && (line.back() == ' ' || line.back() == '\t')) line.remove_suffix(1);
  if (lines.empty()) throwInvalid("ASCII layout: no rows");
  const auto width = lines.front().size();
  GridLayout layout = GridLayout::filled(static_cast<int>(width), static_cast<int>(lines.size()));
  bool anyColor = false;
  std::vector<int> colors(layout.cells.size(), -1);
  for (std::size_t y = 0; y < lines.size(); ++y) {
    if (lines[y].size() != width)
      throwInvalid("ASCII layout: line {} has {} cells, expected {} like line 1", y + 1, lines[y].size(), width);
    for (std::size_t x = 0; x < width; ++x) {
      const char c = lines[y][x];
      const int xi = static_cast<int>(x);
      const int yi = static_cast<int>(y);
      Cell cell = Cell::Floor;
      int color = -1;
      if (c == '#') {
        cell = Cell::Wall;
      } else if (c == '.') {
        cell = Cell::Floor;
      } else if (c == 'L') {
        cell = Cell::Lava;
      } else if (c == 'G') {
        cell = Cell::Goal;
      } else if (c >= '0' && c <= '9') {
        color = c - '0';
      } else if (c >= 'A' && c <= 'J') {
        cell = Cell::Goal;
        color = c - 'A';
      } else if (const char* hit = std::find(std::begin(kAgentAscii), std::end(kAgentAscii), c);
                 hit != std::end(kAgentAscii)) {
        if (layout.agent) throwInvalid("ASCII layout: line {} column {}: a second agent '{}'", y + 1, x + 1, c);
        layout.agent = AgentPose{xi, yi, static_cast<int>(hit - std::begin(kAgentAscii))};
      } else {
        throwInvalid("ASCII layout: line {} column {}: unknown cell character '{}' (expected one of # . L G 0-9 A-J > v < ^)",
                     y + 1, x + 1, c);
      }
      layout.set(xi, yi, cell);
      colors[static_cast<std::size_t>(layout.index(xi, yi))] = color;
      anyColor = anyColor || color >= 0;
    }
  }
  if (anyColor) {
    // In a coloured layout the terminal is the letter of its colour, and colour 6's letter is 'G': a goal read as
    // 'G' there is the terminal of colour 6 (a goal without a colour belongs to layouts without colours).
    for (std::size_t i = 0; i < colors.size(); ++i)
      if (layout.cells[i] == Cell::Goal && colors[i] < 0) colors[i] = 6;
    layout.colors = std::move(colors);
  }
  return layout;
}

bool hasAsciiForm(const GridLayout& layout) {
  return layout.width > 0 && std::all_of(layout.colors.begin(), layout.colors.end(), [](int c) { return c <= 9; });
}

std::string toAsciiLayout(const GridLayout& layout) {
  layout.validate();
  std::string out;
  for (int y = 0; y < layout.height; ++y) {
    for (int x = 0; x < layout.width; ++x) {
      const int color = layout.colorAt(x, y);
      if (color > 9) throwInvalid("ASCII layout: colour {} at ({}, {}) has no character (0..9 only)", color, x, y);
      const Cell cell = layout.at(x, y);
      char c = '.';
      if (layout.agent && layout.agent->x == x && layout.agent->y == y && cell == Cell::Floor && color < 0) {
        c = kAgentAscii[layout.agent->direction];
      } else if (cell == Cell::Wall) {
        c = '#';
      } else if (cell == Cell::Lava) {
        c = 'L';
      } else if (cell == Cell::Goal) {
        c = color >= 0 ? static_cast<char>('A' + color) : 'G';
      } else {
        c = color >= 0 ? static_cast<char>('0' + color) : '.';
      }
      out += c;
    }
    out += '\n';
  }
  return out;
}

GridLayout parseMinigridLayout(std::string_view text) {
  const std::vector<std::string_view> lines = splitLines(text);
  if (lines.empty()) throwInvalid("Minigrid layout: no rows");
  std::size_t widthChars = 0;
  for (const auto line : lines) widthChars = std::max(widthChars, line.size());
  // pprint_grid ends rows with empty cells ("  "), which editors may strip: short rows are padded with spaces.
  const auto width = (widthChars + 1) / 2;
  GridLayout layout = GridLayout::filled(static_cast<int>(width), static_cast<int>(lines.size()));
  for (std::size_t y = 0; y < lines.size(); ++y) {
    std::string row(lines[y]);
    row.resize(2 * width, ' ');
    for (std::size_t x = 0; x < width; ++x) {
      const std::string_view pair = std::string_view(row).substr(2 * x, 2);
      const int xi = static_cast<int>(x);
      const int yi = static_cast<int>(y);
      Cell cell = Cell::Floor;
      if (pair == "  " || pair[0] == 'F') {
        cell = Cell::Floor;
      } else if (pair[0] == 'W') {
        cell = Cell::Wall;
      } else if (pair[0] == 'V' && pair[1] != 'V') {
        cell = Cell::Lava;
      } else if (pair[0] == 'G') {
        cell = Cell::Goal;
      } else if (const char* hit = std::find(std::begin(kAgentMinigrid), std::end(kAgentMinigrid), pair[0]);
                 hit != std::end(kAgentMinigrid) && pair[1] == pair[0]) {
        if (layout.agent) throwInvalid("Minigrid layout: row {} cell {}: a second agent \"{}\"", y + 1, x + 1, pair);
        layout.agent = AgentPose{xi, yi, static_cast<int>(hit - std::begin(kAgentMinigrid))};
      } else {
        throwInvalid("Minigrid layout: row {} cell {}: unsupported object \"{}\" (expected WG, VR, GG, F?, two spaces "
                     "or an agent >> VV << ^^)",
                     y + 1, x + 1, pair);
      }
      layout.set(xi, yi, cell);
    }
  }
  return layout;
}

std::string toMinigridLayout(const GridLayout& layout) {
  layout.validate();
  // A last row of empty cells would be a blank last line, which the reader takes for trailing whitespace: its cells
  // are written as Minigrid's floor tiles ("FB", a blue Floor), which read back as floor.
  const int lastRow = layout.height - 1;
  bool blankLastRow = !(layout.agent && layout.agent->y == lastRow);
  for (int x = 0; x < layout.width && blankLastRow; ++x) blankLastRow = layout.at(x, lastRow) == Cell::Floor;
  std::string out;
  for (int y = 0; y < layout.height; ++y) {
    for (int x = 0; x < layout.width; ++x) {
      if (layout.agent && layout.agent->x == x && layout.agent->y == y) {
        out.append(2, kAgentMinigrid[layout.agent->direction]);
        continue;
      }
      switch (layout.at(x, y)) {
        case Cell::Floor: out += y == lastRow && blankLastRow ? "FB" : "  "; break;
        case Cell::Wall: out += "WG"; break;
        case Cell::Lava: out += "VR"; break;
        case Cell::Goal: out += "GG"; break;
      }
    }
    if (y + 1 < layout.height) out += '\n';
  }
  return out;
}

}  // namespace hscot
