#include "hscot/env/MinigridLava.hpp"

#include "hscot/core/Error.hpp"
#include "hscot/env/FamilyKind.hpp"
#include "hscot/env/LavaFeatures.hpp"

#include <algorithm>

namespace hscot {
namespace {

constexpr ActionId kTurnLeft = 0;
constexpr ActionId kTurnRight = 1;
constexpr ActionId kForward = 2;

GridLayout emptyMinigridRoom(int size) {
  GridLayout layout = GridLayout::filled(size, size);
  layout.addOuterWall();
  layout.agent = AgentPose{1, 1, 0};
  layout.set(size - 2, size - 2, Cell::Goal);
  return layout;
}

}  // namespace

void MinigridLavaParams::validate() const {
  if (kind == MinigridLavaKind::LavaGap && size < 5) throwInvalid("LavaGap: size must be at least 5, got {}", size);
  if (kind == MinigridLavaKind::LavaCrossing) {
    if (size < 5 || size % 2 == 0) throwInvalid("LavaCrossing: size must be odd and at least 5, got {}", size);
    const int candidates = 2 * static_cast<int>((size - 3) / 2);
    if (numCrossings < 0 || numCrossings > candidates)
      throwInvalid("LavaCrossing: numCrossings must be in [0, {}] for size {}, got {}", candidates, size, numCrossings);
  }
  if (numLayouts < 1) throwInvalid("Minigrid lava: layouts (numLayouts) must be at least 1, got {}", numLayouts);
  if (!(gamma >= 0.0 && gamma < 1.0)) throwInvalid("Minigrid lava: gamma must be in [0, 1), got {}", gamma);
}

Vector minigridTaskTrueReward() {
  Vector w(kLavaFeatureDim);
  w << -0.02, -100.0, -0.05, -0.1;
  return w / w.norm();
}

GridLayout sampleLavaGapLayout(int size, Rng& rng) {
  if (size < 5) throwInvalid("LavaGap: size must be at least 5, got {}", size);
  GridLayout layout = emptyMinigridRoom(size);
  const int gapX = static_cast<int>(rng.integer(2, size - 2));  // x first, then y, as Minigrid draws them
  const int gapY = static_cast<int>(rng.integer(1, size - 1));
  for (int y = 1; y <= size - 2; ++y) layout.set(gapX, y, Cell::Lava);
  layout.set(gapX, gapY, Cell::Floor);
  return layout;
}

GridLayout sampleLavaCrossingLayout(int size, int numCrossings, Rng& rng) {
  MinigridLavaParams check;
  check.kind = MinigridLavaKind::LavaCrossing;
  check.size = size;
  check.numCrossings = numCrossings;
  check.validate();
  GridLayout layout = emptyMinigridRoom(size);

  // Candidate rivers: vertical at even columns, horizontal at even rows, strictly inside.
  struct River {
    bool vertical;
    int index;
  };
  std::vector<River> rivers;
  for (int i = 2; i < size - 2; i += 2) rivers.push_back({true, i});
  for (int j = 2; j < size - 2; j += 2) rivers.push_back({false, j});
  rng.shuffle(std::span<River>(rivers));
  rivers.resize(static_cast<std::size_t>(numCrossings));
  std::vector<int> riversV;
  std::vector<int> riversH;
  for (const River& r : rivers) (r.vertical ? riversV : riversH).push_back(r.index);
  std::sort(riversV.begin(), riversV.end());
  std::sort(riversH.begin(), riversH.end());

  for (const int j : riversH)
    for (int i = 1; i <= size - 2; ++i) layout.set(i, j, Cell::Lava);
  for (const int i : riversV)
    for (int j = 1; j <= size - 2; ++j) layout.set(i, j, Cell::Lava);

  // A monotone route of room-to-room moves: 'h' crosses the next vertical river, 'v' the next horizontal one.
  std::vector<char> path(riversV.size(), 'h');
  path.insert(path.end(), riversH.size(), 'v');
  rng.shuffle(std::span<char>(path));
  std::vector<int> limitsV{0};
  limitsV.insert(limitsV.end(), riversV.begin(), riversV.end());
  limitsV.push_back(size - 1);
  std::vector<int> limitsH{0};
  limitsH.insert(limitsH.end(), riversH.begin(), riversH.end());
  limitsH.push_back(size - 1);
  std::size_t roomI = 0;
  std::size_t roomJ = 0;
  for (const char step : path) {
    int i = 0;
    int j = 0;
    if (step == 'h') {
      i = limitsV[roomI + 1];
      j = static_cast<int>(rng.integer(limitsH[roomJ] + 1, limitsH[roomJ + 1]));
      ++roomI;
    } else {
      i = static_cast<int>(rng.integer(limitsV[roomI] + 1, limitsV[roomI + 1]));
      j = limitsH[roomJ + 1];
      ++roomJ;
    }
    layout.set(i, j, Cell::Floor);
  }
  return layout;
}

GridLayout sampleMinigridLavaLayout(const MinigridLavaParams& params, Rng& rng) {
  params.validate();
  return params.kind == MinigridLavaKind::LavaGap ? sampleLavaGapLayout(params.size, rng)
                                                  : sampleLavaCrossingLayout(params.size, params.numCrossings, rng);
}

Mdp buildMinigridLavaMdp(const GridLayout& layout, const MinigridLavaParams& params, std::string name) {
  layout.validate();
  const Matrix cellFeatures = lavaCellFeatures(layout);
  const int A = params.includeNoOps ? 7 : 3;

  MdpSpec spec;
  std::vector<int> firstStateOfCell(layout.cells.size(), -1);
  for (int y = 0; y < layout.height; ++y)
    for (int x = 0; x < layout.width; ++x) {
      if (layout.at(x, y) == Cell::Wall) continue;
      firstStateOfCell[static_cast<std::size_t>(layout.index(x, y))] = static_cast<int>(spec.labels.size());
      for (int dir = 0; dir < 4; ++dir) spec.labels.push_back({x, y, dir});
    }
  const int S = static_cast<int>(spec.labels.size());
  auto stateOf = [&](int x, int y, int dir) {
    return static_cast<StateId>(firstStateOfCell[static_cast<std::size_t>(layout.index(x, y))] + dir);
  };

  spec.name = std::move(name);
  spec.numStates = S;
  spec.numActions = A;
  spec.actionNames = {"left", "right", "forward"};
  if (params.includeNoOps) spec.actionNames.insert(spec.actionNames.end(), {"pickup", "drop", "toggle", "done"});
  spec.gamma = params.gamma;
  spec.featureNames = lavaFeatureNames();
  spec.features.resize(S, kLavaFeatureDim);
  spec.transitions.resize(static_cast<std::size_t>(S) * static_cast<std::size_t>(A));
  for (StateId s = 0; s < S; ++s) {
    const StateLabel& at = spec.labels[static_cast<std::size_t>(s)];
    spec.features.row(s) = cellFeatures.row(layout.index(at.x, at.y));
    const Cell cell = layout.at(at.x, at.y);
    const bool terminal = cell == Cell::Goal || (cell == Cell::Lava && params.lavaIsTerminal);
    if (terminal) spec.terminals.push_back(s);
    // Terminal lava ends the episode badly (a failure); passable lava is a hazard.
    spec.kinds.push_back(cell == Cell::Goal   ? StateKind::Goal
                         : cell == Cell::Lava ? (params.lavaIsTerminal ? StateKind::Failure : StateKind::Hazard)
                                              : StateKind::Floor);
    for (ActionId a = 0; a < A; ++a) {
      StateId next = s;
      if (!terminal) {
        if (a == kTurnLeft) next = stateOf(at.x, at.y, (at.direction + 3) % 4);
        else if (a == kTurnRight) next = stateOf(at.x, at.y, (at.direction + 1) % 4);
        else if (a == kForward) {
          const int fx = at.x + kDirectionDx[at.direction];
          const int fy = at.y + kDirectionDy[at.direction];
          if (layout.contains(fx, fy) && layout.at(fx, fy) != Cell::Wall) next = stateOf(fx, fy, at.direction);
        }
      }
      spec.transitions[static_cast<std::size_t>(s) * static_cast<std::size_t>(A) + static_cast<std::size_t>(a)] = {
          {next, 1.0}};
    }
  }
  const AgentPose start = layout.agent.value_or(AgentPose{1, 1, 0});
  if (!layout.contains(start.x, start.y) || layout.at(start.x, start.y) == Cell::Wall)
    throwInvalid("Minigrid lava: the start ({}, {}) is not a walkable cell", start.x, start.y);
  spec.startDistribution = Vector::Zero(S);
  spec.startDistribution(stateOf(start.x, start.y, start.direction)) = 1.0;
  return Mdp(std::move(spec));
}

StateId minigridStateOf(const Mdp& mdp, int x, int y, int direction) {
  if (!mdp.hasLabels()) throwInvalid("minigridStateOf: the MDP has no state labels");
  for (StateId s = 0; s < mdp.numStates(); ++s) {
    const StateLabel& label = mdp.label(s);
    if (label.x == x && label.y == y && label.direction == direction) return s;
  }
  return -1;
}

EnvironmentFamily makeMinigridLavaFamily(const MinigridLavaParams& params, std::uint64_t seed, std::string name,
                                         int members) {
  params.validate();
  const Rng root(seed);
  EnvironmentFamily family;
  family.name = std::move(name);
  family.seed = seed;
  family.trueReward = params.reward == MinigridReward::Task ? minigridTaskTrueReward() : lavaTrueReward();
  for (int i = 0; i < membersToMake(params.numLayouts, members); ++i) {
    Rng layoutRng = root.child("layout", {static_cast<std::uint64_t>(i)});
    family.layouts.push_back(sampleMinigridLavaLayout(params, layoutRng));
    family.mdps.push_back(buildMinigridLavaMdp(family.layouts.back(), params, fmt::format("{}[{}]", family.name, i)));
  }
  return family;
}

namespace {

MinigridLavaParams minigridLavaParams(const FamilyParameters& p) {
  MinigridLavaParams params;
  params.kind = p.text("kind") == "lavagap" ? MinigridLavaKind::LavaGap : MinigridLavaKind::LavaCrossing;
  params.size = p.integer("size");
  params.numCrossings = p.integer("crossings");
  params.numLayouts = p.integer("layouts");
  params.reward = p.text("reward") == "minigrid-task" ? MinigridReward::Task : MinigridReward::LavaWorld;
  params.lavaIsTerminal = p.boolean("lava_terminal");
  params.includeNoOps = p.boolean("no_ops");
  params.gamma = p.number("gamma");
  return params;
}

}  // namespace

FamilyKind minigridLavaFamilyKind() {
  const MinigridLavaParams defaults;
  FamilyKind kind;
  kind.name = "minigrid-lava";
  kind.description = "Minigrid's LavaGap and LavaCrossing rooms as (x, y, direction) MDPs, three actions";
  kind.parameters = {
      {"kind", std::string("lavagap"), "\"lavagap\" (one lava column with a gap) or \"lavacrossing\" (lava rivers)", 0,
       0, {"lavagap", "lavacrossing"}},
      {"size", std::int64_t{defaults.size}, "room side, walls included (lavacrossing: odd)", 5, 51, {}},
      {"crossings", std::int64_t{defaults.numCrossings}, "lavacrossing: the number of lava rivers N", 0, 48, {}},
      layoutsParameter(defaults.numLayouts),
      {"reward", std::string("minigrid-task"),
       "w*: \"minigrid-task\" (reach the goal, never enter lava) or \"lavaworld\" (the paper's LavaWorld w*)", 0, 0,
       {"minigrid-task", "lavaworld"}},
      {"lava_terminal", defaults.lavaIsTerminal, "lava ends the episode, as in Minigrid (false: passable and costly)", 0,
       0, {}},
      {"no_ops", defaults.includeNoOps, "add Minigrid's unused actions pickup, drop, toggle, done as self-loops", 0, 0,
       {}},
      gammaParameter(),
  };
  kind.resolve = [](FamilySpec& spec, const std::filesystem::path&) {
    const MinigridLavaParams params = minigridLavaParams(spec.parameters);
    params.validate();
    requireFamilyStates(params.numLayouts, 4.0 * (params.size - 2) * (params.size - 2));
    spec.shape = {.members = params.numLayouts, .states = 4 * (params.size - 2) * (params.size - 2),
                  .actions = params.includeNoOps ? 7 : 3, .successors = 1, .gamma = params.gamma};  // deterministic
    spec.dimension = kLavaFeatureDim;
  };
  kind.stateFrame = [](const FamilySpec& spec) {  // tabular features: the room inside its walls, four directions
    const int n = spec.parameters.integer("size");
    return gridStateFrame(n, n, 1, true);
  };
  kind.make = [](const FamilySpec& spec, std::uint64_t seed, int members) {
    return makeMinigridLavaFamily(minigridLavaParams(spec.parameters), seed, spec.name, members);
  };
  return kind;
}

}  // namespace hscot
