#include "hscot/env/Registry.hpp"

#include "hscot/core/Error.hpp"
#include "hscot/env/GridWorld.hpp"
#include "hscot/env/LavaWorld.hpp"
#include "hscot/env/MinigridLava.hpp"
#include "hscot/env/TwoMdpExample.hpp"

namespace hscot {
namespace {

RegistryEntry lavaGapEntry(int size) {
  return {fmt::format("lavagap-s{}", size),
          fmt::format("Minigrid LavaGapS{}: {}×{} room, one lava column with one gap; states (x, y, dir)", size, size,
                      size),
          [size](std::uint64_t seed) {
            MinigridLavaParams params;
            params.kind = MinigridLavaKind::LavaGap;
            params.size = size;
            return makeMinigridLavaFamily(params, seed, fmt::format("lavagap-s{}", size));
          }};
}

RegistryEntry lavaCrossingEntry(int size, int crossings) {
  return {fmt::format("lavacrossing-s{}n{}", size, crossings),
          fmt::format("Minigrid LavaCrossingS{}N{}: {}×{} room, {} lava river(s) with one opening each; states (x, y, dir)",
                      size, crossings, size, size, crossings),
          [size, crossings](std::uint64_t seed) {
            MinigridLavaParams params;
            params.kind = MinigridLavaKind::LavaCrossing;
            params.size = size;
            params.numCrossings = crossings;
            return makeMinigridLavaFamily(params, seed, fmt::format("lavacrossing-s{}n{}", size, crossings));
          }};
}

std::vector<RegistryEntry> buildRegistry() {
  std::vector<RegistryEntry> entries;
  entries.push_back({"gridworld", "paper GridWorld: 50 layouts, 6×6, 4 one-hot colours, one terminal, γ = 0.99",
                     [](std::uint64_t seed) { return makeGridWorldFamily(GridWorldParams{}, seed); }});
  entries.push_back({"lavaworld",
                     "paper LavaMiniGrid: 50 layouts, 8×8 with outer walls (36 states), passable lava, 4 lava features",
                     [](std::uint64_t seed) { return makeLavaWorldFamily(LavaWorldParams{}, seed); }});
  entries.push_back({"lavaworld-open",
                     "LavaMiniGrid as the authors ran it: 8×8 without walls (64 states)", [](std::uint64_t seed) {
                       LavaWorldParams params;
                       params.walls = false;
                       return makeLavaWorldFamily(params, seed);
                     }});
  for (const int size : {5, 6, 7}) entries.push_back(lavaGapEntry(size));
  for (const int crossings : {1, 2, 3}) entries.push_back(lavaCrossingEntry(9, crossings));
  entries.push_back(lavaCrossingEntry(11, 5));
  entries.push_back({"two-mdp", "the paper's Fig. 4 example: two 2×3 GridWorlds with red and blue cells",
                     [](std::uint64_t seed) { return makeTwoMdpExample(seed); }});
  return entries;
}

}  // namespace

const std::vector<RegistryEntry>& environmentRegistry() {
  static const std::vector<RegistryEntry> entries = buildRegistry();
  return entries;
}

EnvironmentFamily makeEnvironmentFamily(const std::string& name, std::uint64_t seed) {
  for (const RegistryEntry& entry : environmentRegistry())
    if (entry.name == name) return entry.make(seed);
  std::string known;
  for (const RegistryEntry& entry : environmentRegistry()) known += (known.empty() ? "" : ", ") + entry.name;
  throwInvalid("unknown environment '{}' (known: {})", name, known);
}

}  // namespace hscot
