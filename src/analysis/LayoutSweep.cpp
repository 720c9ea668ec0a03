#include "hscot/analysis/LayoutSweep.hpp"

#include "AnalysisJson.hpp"
#include "hscot/analysis/ConeVolume.hpp"
#include "hscot/analysis/GridArea.hpp"
#include "hscot/core/Error.hpp"
#include "hscot/core/Parallel.hpp"
#include "hscot/core/ReferenceNumbers.hpp"
#include "hscot/env/FourMoveGrid.hpp"
#include "hscot/lp/LpBackends.hpp"

#include <algorithm>
#include <bit>
#include <span>
#include <cmath>
#include <set>

namespace hscot {
namespace {

using analysis_detail::Json;

void meanStd(const std::vector<double>& x, double& mean, double& sd) {
  mean = 0.0;
  for (const double v : x) mean += v;
  mean /= static_cast<double>(x.size());
  double ss = 0.0;
  for (const double v : x) ss += (v - mean) * (v - mean);
  sd = std::sqrt(ss / static_cast<double>(x.size()));
}

LayoutRecord analyzeLayout(const TwoColourLayout& layout, int gridResolution, LpSolver& solver) {
  const Mdp mdp = buildTwoColourMdp(layout);
  const Vector w = twoColourTrueReward();
  const SolvedEnvironment solved = solveEnvironment(mdp, w);
  const Gbec gbec = optimalDemonstrationGbec(mdp, solved, w, solver);
  LayoutRecord r;
  r.k = layout.redCount();
  r.layout = layout;
  r.optimalActions = solved.optimal.optimalActions;
  r.keptRows = gbec.keptRows;
  r.margins = gbec.margins;
  r.trueRewardFeasible = gbec.trueRewardFeasible;
  r.allRows = static_cast<int>(gbec.rows.rows());
  r.gridArea = squareGridFraction(gbec.keptRows, gridResolution);
  r.exactSquareArea = exactSquareFraction(gbec.keptRows);
  r.volume = coneVolume2d(gbec.keptRows).value;
  return r;
}

}  // namespace

int TwoColourLayout::redCount() const { return static_cast<int>(std::count(red.begin(), red.end(), true)); }

std::vector<TwoColourLayout> enumerateTwoColourLayouts(int k) {
  if (k < 0 || k > 6) throwInvalid("enumerateTwoColourLayouts: k = {} red cells, expected 0..6", k);
  std::vector<TwoColourLayout> out;
  for (int terminal = 0; terminal < 6; ++terminal)
    for (unsigned mask = 0; mask < 64u; ++mask) {
      // Lexicographic order of subsets = ascending order of the reversed bit patterns; enumerate by mask and sort.
      if (std::popcount(mask) != k) continue;
      TwoColourLayout l;
      for (int c = 0; c < 6; ++c) l.red[static_cast<std::size_t>(c)] = (mask >> c) & 1u;
      l.terminal = terminal;
      out.push_back(l);
    }
  // Order: terminal, then the red cells as an ascending index list (lexicographic), as itertools.combinations.
  std::stable_sort(out.begin(), out.end(), [](const TwoColourLayout& a, const TwoColourLayout& b) {
    if (a.terminal != b.terminal) return a.terminal < b.terminal;
    std::vector<int> ra, rb;
    for (int c = 0; c < 6; ++c) {
      if (a.red[static_cast<std::size_t>(c)]) ra.push_back(c);
      if (b.red[static_cast<std::size_t>(c)]) rb.push_back(c);
    }
    return ra < rb;
  });
  return out;
}

GridLayout toGridLayout(const TwoColourLayout& layout) {
  if (layout.terminal < 0 || layout.terminal > 5) throwInvalid("toGridLayout: terminal {} is not a cell 0..5", layout.terminal);
  GridLayout grid = GridLayout::filled(3, 2);
  grid.colors.assign(6, 1);
  for (std::size_t c = 0; c < 6; ++c)
    if (layout.red[c]) grid.colors[c] = 0;
  grid.cells[static_cast<std::size_t>(layout.terminal)] = Cell::Goal;
  return grid;
}

Mdp buildTwoColourMdp(const TwoColourLayout& layout) {
  const GridLayout grid = toGridLayout(layout);
  Matrix cellFeatures = Matrix::Zero(6, 2);
  for (Eigen::Index c = 0; c < 6; ++c) cellFeatures(c, grid.colors[static_cast<std::size_t>(c)] == 0 ? 0 : 1) = 1.0;
  FourMoveGridOptions options;
  options.gamma = 0.99;
  options.featureNames = {"red", "blue"};
  return buildFourMoveGridMdp(grid, cellFeatures, options);
}

Mdp buildColourGridMdp(const std::array<int, 6>& colours, int terminal, int numColours) {
  if (numColours < 1) throwInvalid("buildColourGridMdp: {} colours, expected at least 1", numColours);
  if (terminal < 0 || terminal > 5) throwInvalid("buildColourGridMdp: terminal {} is not a cell 0..5", terminal);
  GridLayout grid = GridLayout::filled(3, 2);
  grid.colors.assign(colours.begin(), colours.end());
  grid.cells[static_cast<std::size_t>(terminal)] = Cell::Goal;
  Matrix cellFeatures = Matrix::Zero(6, numColours);
  for (Eigen::Index c = 0; c < 6; ++c) {
    const int colour = colours[static_cast<std::size_t>(c)];
    if (colour < 0 || colour >= numColours)
      throwInvalid("buildColourGridMdp: cell {} has colour {}, expected 0..{}", c, colour, numColours - 1);
    cellFeatures(c, colour) = 1.0;
  }
  FourMoveGridOptions options;
  options.gamma = 0.99;
  for (int k = 0; k < numColours; ++k) options.featureNames.push_back(fmt::format("c{}", k));
  return buildFourMoveGridMdp(grid, cellFeatures, options);
}

Vector twoColourTrueReward() { return Vector{{-0.9701425, -0.24253563}}; }

LayoutSweepResult runLayoutSweep(const LayoutSweepOptions& options) {
  if (options.perK < 1) throwInvalid("layout sweep: perK {} must be at least 1", options.perK);
  if (options.gridResolution < 2) throwInvalid("layout sweep: grid resolution {} must be at least 2", options.gridResolution);
  const Rng root(options.seed);
  std::vector<TwoColourLayout> sample;
  for (int k = 1; k <= 5; ++k) {
    std::vector<TwoColourLayout> all = enumerateTwoColourLayouts(k);
    Rng stream = root.child("layouts", {static_cast<std::uint64_t>(k)});
    stream.shuffle(std::span<TwoColourLayout>(all));
    const auto take = std::min<std::size_t>(all.size(), static_cast<std::size_t>(options.perK));
    for (std::size_t i = 0; i < take; ++i) sample.push_back(all[i]);
    for (std::size_t i = take; i < static_cast<std::size_t>(options.perK); ++i)
      sample.push_back(all[static_cast<std::size_t>(stream.below(all.size()))]);
  }
  LayoutSweepResult result;
  result.options = options;
  result.layouts.resize(sample.size());
  parallelFor(sample.size(), options.threads, [&](std::size_t i) {
    const auto solver = makeDefaultLpSolver();
    result.layouts[i] = analyzeLayout(sample[i], options.gridResolution, *solver);
  });
  std::set<std::pair<int, unsigned>> distinct;
  double rows = 0.0;
  result.minRows = std::numeric_limits<int>::max();
  for (const LayoutRecord& r : result.layouts) {
    unsigned mask = 0;
    for (std::size_t c = 0; c < 6; ++c) mask |= r.layout.red[c] ? 1u << c : 0u;
    distinct.insert({r.layout.terminal, mask});
    if (r.trueRewardFeasible) ++result.feasible;
    const int n = static_cast<int>(r.keptRows.rows());
    result.minRows = std::min(result.minRows, n);
    result.maxRows = std::max(result.maxRows, n);
    rows += n;
  }
  result.distinct = static_cast<int>(distinct.size());
  result.meanRows = rows / static_cast<double>(result.layouts.size());
  for (int k = 1; k <= 5; ++k) {
    LayoutGroupStats g;
    g.k = k;
    std::vector<double> grid, exact, volume;
    for (const LayoutRecord& r : result.layouts)
      if (r.k == k) {
        grid.push_back(r.gridArea);
        exact.push_back(r.exactSquareArea);
        volume.push_back(r.volume);
      }
    g.count = static_cast<int>(grid.size());
    meanStd(grid, g.gridMean, g.gridStd);
    meanStd(exact, g.exactMean, g.exactStd);
    meanStd(volume, g.volumeMean, g.volumeStd);
    if (options.population) {
      const std::vector<TwoColourLayout> all = enumerateTwoColourLayouts(k);
      std::vector<LayoutRecord> records(all.size());
      parallelFor(all.size(), options.threads, [&](std::size_t i) {
        const auto solver = makeDefaultLpSolver();
        records[i] = analyzeLayout(all[i], 2, *solver);
      });
      for (const LayoutRecord& r : records) {
        g.populationSquareMean += r.exactSquareArea;
        g.populationVolumeMean += r.volume;
      }
      g.populationCount = static_cast<int>(all.size());
      g.populationSquareMean /= static_cast<double>(all.size());
      g.populationVolumeMean /= static_cast<double>(all.size());
    }
    result.groups.push_back(g);
  }
  return result;
}

nlohmann::ordered_json toJson(const LayoutSweepResult& result) {
  using analysis_detail::toJsonRows;
  Json j;
  j["analysis"] = "layout-sweep";
  j["seed"] = result.options.seed;
  j["per_k"] = result.options.perK;
  j["grid_resolution"] = result.options.gridResolution;
  j["true_reward"] = analysis_detail::toJsonVector(twoColourTrueReward());
  j["layouts_total"] = result.layouts.size();
  j["distinct"] = result.distinct;
  j["true_reward_feasible"] = result.feasible;
  j["rows"] = {{"min", result.minRows}, {"max", result.maxRows}, {"mean", result.meanRows}};
  Json groups = Json::array();
  for (const LayoutGroupStats& g : result.groups)
    groups.push_back({{"k", g.k},
                      {"count", g.count},
                      {"grid_mean", g.gridMean},
                      {"grid_std", g.gridStd},
                      {"exact_square_mean", g.exactMean},
                      {"exact_square_std", g.exactStd},
                      {"G_mean", g.volumeMean},
                      {"G_std", g.volumeStd},
                      {"population_count", g.populationCount},
                      {"population_square_mean", g.populationSquareMean},
                      {"population_G_mean", g.populationVolumeMean}});
  j["groups"] = groups;
  // The authors' run (data/reference/reference-numbers.json): area mean ± std by k, and its counts.
  const nlohmann::json& authors = referenceEntry("/authors/layout_sweep");
  j["authors"] = {{"grid_mean", authors.at("grid_mean")},
                  {"grid_std", authors.at("grid_std")},
                  {"distinct", authors.at("distinct")},
                  {"true_reward_feasible", authors.at("true_reward_feasible")},
                  {"rows", {{"min", authors.at("rows").at("min")},
                            {"max", authors.at("rows").at("max")},
                            {"mean", authors.at("rows").at("mean")}}}};
  Json layouts = Json::array();
  for (const LayoutRecord& r : result.layouts) {
    Json l;
    l["k"] = r.k;
    Json red = Json::array();
    for (const bool b : r.layout.red) red.push_back(b);
    l["red"] = red;
    l["terminal"] = r.layout.terminal;
    l["optimal_actions"] = r.optimalActions;
    l["kept_rows"] = toJsonRows(r.keptRows);
    l["margins"] = r.margins;
    l["true_reward_feasible"] = r.trueRewardFeasible;
    l["grid_area"] = r.gridArea;
    l["exact_square_area"] = r.exactSquareArea;
    l["G"] = r.volume;
    layouts.push_back(l);
  }
  j["layouts"] = layouts;
  return j;
}

std::string toCsv(const LayoutSweepResult& result) {
  using analysis_detail::csvNumber;
  std::string out = "index,k,terminal,red_cells,kept_rows,grid_area,exact_square_area,G,true_reward_feasible\n";
  for (std::size_t i = 0; i < result.layouts.size(); ++i) {
    const LayoutRecord& r = result.layouts[i];
    std::string red;
    for (std::size_t c = 0; c < 6; ++c)
      if (r.layout.red[c]) {
        if (!red.empty()) red += ' ';
        red += std::to_string(c);
      }
    out += fmt::format("{},{},{},{},{},{},{},{},{}\n", i, r.k, r.layout.terminal, red, r.keptRows.rows(),
                       csvNumber(r.gridArea), csvNumber(r.exactSquareArea), csvNumber(r.volume),
                       r.trueRewardFeasible ? 1 : 0);
  }
  return out;
}

}  // namespace hscot
