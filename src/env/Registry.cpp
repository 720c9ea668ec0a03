#include "hscot/env/Registry.hpp"

#include "hscot/core/Error.hpp"

#include <fmt/format.h>

namespace hscot {
namespace {

RegistryEntry lavaGapEntry(int size) {
  return {.name = fmt::format("lavagap-s{}", size),
          .description = fmt::format(
              "Minigrid LavaGapS{}: {}×{} room, one lava column with one gap; states (x, y, dir)", size, size, size),
          .kind = "minigrid-lava",
          .preset = {{"kind", std::string("lavagap")}, {"size", std::int64_t{size}}}};
}

RegistryEntry lavaCrossingEntry(int size, int crossings) {
  return {.name = fmt::format("lavacrossing-s{}n{}", size, crossings),
          .description = fmt::format(
              "Minigrid LavaCrossingS{}N{}: {}×{} room, {} lava river(s) with one opening each; states (x, y, dir)",
              size, crossings, size, size, crossings),
          .kind = "minigrid-lava",
          .preset = {{"kind", std::string("lavacrossing")},
                     {"size", std::int64_t{size}},
                     {"crossings", std::int64_t{crossings}}}};
}

std::vector<RegistryEntry> buildRegistry() {
  std::vector<RegistryEntry> entries;
  entries.push_back({.name = "gridworld",
                     .description = "paper GridWorld: 50 layouts, 6×6, 4 one-hot colours, one terminal, γ = 0.99",
                     .kind = "gridworld"});
  entries.push_back({.name = "lavaworld",
                     .description = "paper LavaMiniGrid: 50 layouts, 8×8 with outer walls (36 states), passable "
                                    "lava, 4 lava features",
                     .kind = "lavaworld"});
  entries.push_back({.name = "lavaworld-open",
                     .description = "LavaMiniGrid as the authors ran it: 8×8 without walls (64 states)",
                     .kind = "lavaworld",
                     .preset = {{"walls", false}}});
  for (const int size : {5, 6, 7}) entries.push_back(lavaGapEntry(size));
  for (const int crossings : {1, 2, 3}) entries.push_back(lavaCrossingEntry(9, crossings));
  entries.push_back(lavaCrossingEntry(11, 5));
  entries.push_back({.name = "two-mdp",
                     .description = "the paper's Fig. 4 example: two 2×3 GridWorlds with red and blue cells",
                     .kind = "two-mdp"});
  entries.push_back({.name = "gridworld-sparse",
                     .description = "feature-sparse GridWorld: 50 layouts, 6×6, 8 colours, 2–4 per layout",
                     .kind = "feature-sparse-gridworld"});
  entries.push_back({.name = "gridworld-blocked",
                     .description = "blocked GridWorld: 50 layouts, 6×6, 6 colours, the cells of 1–2 of them walls in "
                                    "each layout",
                     .kind = "blocked-gridworld"});
  return entries;
}

}  // namespace

FamilySpec RegistryEntry::spec() const {
  FamilySpec spec = defaultFamilySpec(familyKind(kind), name);
  for (const auto& [key, value] : preset) spec.parameters.set(key, value);
  resolveFamilySpec(spec);
  return spec;
}

EnvironmentFamily RegistryEntry::make(std::uint64_t seed) const { return makeFamily(spec(), seed); }

const std::vector<RegistryEntry>& environmentRegistry() {
  static const std::vector<RegistryEntry> entries = buildRegistry();
  return entries;
}

const RegistryEntry* findRegistryEntry(std::string_view name) {
  for (const RegistryEntry& entry : environmentRegistry())
    if (entry.name == name) return &entry;
  return nullptr;
}

FamilySpec namedFamilySpec(std::string_view name) {
  if (const RegistryEntry* entry = findRegistryEntry(name)) {
    FamilySpec spec = defaultFamilySpec(familyKind(entry->kind), entry->name);
    for (const auto& [key, value] : entry->preset) spec.parameters.set(key, value);
    return spec;
  }
  for (const FamilyKind& kind : familyKinds())
    if (kind.name == name) return defaultFamilySpec(kind, kind.name);
  std::string known;
  for (const RegistryEntry& entry : environmentRegistry()) known += (known.empty() ? "" : ", ") + entry.name;
  for (const FamilyKind& kind : familyKinds())
    if (findRegistryEntry(kind.name) == nullptr) known += ", " + kind.name;
  throwInvalid("unknown environment '{}' (known: {})", name, known);
}

EnvironmentFamily makeEnvironmentFamily(const std::string& name, std::uint64_t seed) {
  FamilySpec spec = namedFamilySpec(name);
  resolveFamilySpec(spec);
  return makeFamily(spec, seed);
}

}  // namespace hscot
