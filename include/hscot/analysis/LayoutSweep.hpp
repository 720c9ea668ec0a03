#pragma once
// The layout sweep (Appendix "Feasible reward regions across sampled layouts", Figs. 9–10; docs/reference-behaviour.md
// §11.3): 2 × 3 GridWorlds with red [1, 0] and blue [0, 1] cells, γ = 0.99, deterministic moves, the two-MDP
// example's w* = [−0.9701425, −0.24253563]. For k = 1..5 red cells: all (terminal ∈ 0..5, red subset of size k)
// combinations, 6·C(6, k) of them (36, 90, 120, 90, 36), shuffled by stream ("layouts", k); the first `perK` are
// taken, and when fewer exist all are taken and padded with uniformly drawn repeats (as the authors did; the
// terminal may be red). Per layout: value iteration, the gBEC of all optimal demonstrations with redundancy
// removal (analysis/Gbec.hpp), the authors' area (fraction of a 300 × 300 grid on [−1, 1]²), its exact value and
// the exact G (fraction of the unit disk).
// Besides the sample, the exact population means over all 6·C(6, k) layouts (independent of any random stream)
// are reported.
#include "hscot/analysis/Gbec.hpp"
#include "hscot/core/Rng.hpp"
#include "hscot/env/GridLayout.hpp"

#include <nlohmann/json.hpp>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace hscot {

/// A 2 × 3 two-colour layout: red[c] for the 6 cells (row-major), the terminal cell.
struct TwoColourLayout {
  std::array<bool, 6> red{};
  int terminal = 0;
  int redCount() const;
  bool operator==(const TwoColourLayout&) const = default;
};

/// Every layout with k red cells (terminal outer loop 0..5, red subsets in lexicographic order).
[[nodiscard]] std::vector<TwoColourLayout> enumerateTwoColourLayouts(int k);
/// The grid layout (colour 0 = red, 1 = blue; the terminal a Goal cell) and its MDP.
[[nodiscard]] GridLayout toGridLayout(const TwoColourLayout& layout);
[[nodiscard]] Mdp buildTwoColourMdp(const TwoColourLayout& layout);
/// A 2 × 3 grid with one-hot features of `numColours` colours (colours[c] for the 6 cells, row-major) and the given
/// terminal cell; γ = 0.99, deterministic moves.
[[nodiscard]] Mdp buildColourGridMdp(const std::array<int, 6>& colours, int terminal, int numColours);
/// The two-MDP example's w*.
[[nodiscard]] Vector twoColourTrueReward();

struct LayoutSweepOptions {
  int perK = 40;
  int gridResolution = 300;
  bool population = true;  ///< also compute the exact means over all layouts of each k
  std::uint64_t seed = 1337;
  unsigned threads = 0;
};

struct LayoutRecord {
  int k = 0;
  TwoColourLayout layout;
  std::vector<std::vector<ActionId>> optimalActions;
  Matrix keptRows;
  std::vector<double> margins;
  bool trueRewardFeasible = true;
  int allRows = 0;
  double gridArea = 0.0;
  double exactSquareArea = 0.0;
  double volume = 0.0;  ///< G (exact, unit disk)
};

struct LayoutGroupStats {
  int k = 0;
  int count = 0;
  double gridMean = 0.0, gridStd = 0.0;  ///< the authors' area
  double exactMean = 0.0, exactStd = 0.0;  ///< exact square fraction
  double volumeMean = 0.0, volumeStd = 0.0;  ///< G
  double populationSquareMean = 0.0;  ///< exact square fraction averaged over all layouts with k red cells
  double populationVolumeMean = 0.0;
  int populationCount = 0;
};

struct LayoutSweepResult {
  LayoutSweepOptions options;
  std::vector<LayoutRecord> layouts;  ///< in sampling order, k = 1 first
  std::vector<LayoutGroupStats> groups;
  int distinct = 0;
  int feasible = 0;  ///< layouts whose gBEC contains w*
  int minRows = 0, maxRows = 0;
  double meanRows = 0.0;
};

[[nodiscard]] LayoutSweepResult runLayoutSweep(const LayoutSweepOptions& options = {});

[[nodiscard]] nlohmann::ordered_json toJson(const LayoutSweepResult& result);
/// One line per layout.
[[nodiscard]] std::string toCsv(const LayoutSweepResult& result);

}  // namespace hscot
