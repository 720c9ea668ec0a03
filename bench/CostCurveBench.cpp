// Cost curves: one GridWorld cell (hscot run on ONE thread) with one parameter grown at a time from the paper's
// point — 6×6, d = 4, 50 layouts, 500 rollouts per state, budget 10,000, horizon 150, every teacher of the paper
// sweep (HSCOT, uniform × 10, implication HSCOT, two SCOTs) — for comparisons and for E-stops.
//   BM_CostCurve/<modality>/<parameter>/<value>
// Counters: seconds per stage (family, solve, candidates, universe, teach_<method>, learn, evaluate: the thread
// times of CellResult.seconds and of each run), total, and peak_mib, the peak resident memory of the cell (the
// process's high-water mark is reset before it: /proc/self/clear_refs).
// Drawn, with fitted exponents, by scripts/cost-curves.sh (docs/performance.md "Cost curves"). Not meant for the
// default `hscot_bench` run: select it with --benchmark_filter=CostCurve (about 5 minutes).
#include "hscot/config/CellConfig.hpp"
#include "hscot/run/CellRun.hpp"

#include <benchmark/benchmark.h>
#include <fmt/format.h>
#ifdef __GLIBC__
#include <malloc.h>
#endif

#include <array>
#include <fstream>
#include <string>

namespace {

struct Curve {
  const char* parameter;
  std::array<long, 5> values;
};

// The paper's values are 50 layouts, side 6, d 4, 500 rollouts, budget 10,000.
constexpr std::array<Curve, 5> kCurves{{
    {"layouts", {50, 200, 800, 2000, 5000}},
    {"side", {6, 10, 15, 20, 30}},
    {"d", {4, 8, 12, 16, 32}},
    {"rollouts", {50, 200, 500, 2000, 5000}},
    {"budget", {1000, 10000, 30000, 100000, 1000000}},
}};
constexpr std::array<const char*, 2> kModalities{"comparison", "estop"};

/// The cell's TOML: the paper's point with `parameter` set to `value`.
std::string cellText(const char* modality, const Curve& curve, long value) {
  const std::string p = curve.parameter;
  return fmt::format(
      "[environment]\nfamily = \"gridworld\"\nseed = 1337\nlayouts = {}\nsize = {}\ncolors = {}\n"
      "[feedback]\nmodalities = [\"{}\"]\ntrajs_per_state = {}\nmax_horizon = 150\ntotal_budget = {}\n"
      "[teaching]\nmethods = [\"hscot\", \"uniform\", \"hscot-implication\", \"scot-largest\", \"scot-random\"]\n"
      "uniform_trials = 10\n",
      p == "layouts" ? value : 50, p == "side" ? value : 6, p == "d" ? value : 4, modality,
      p == "rollouts" ? value : 500, p == "budget" ? value : 10000);
}

/// Resets the peak resident set size (VmHWM) to the current one (Linux ≥ 4.0), after handing the memory the previous
/// points freed back to the system (glibc keeps it otherwise, and it would count as resident); false where the reset
/// is not possible.
bool resetPeakMemory() {
#ifdef __GLIBC__
  malloc_trim(0);
#endif
  std::ofstream clear("/proc/self/clear_refs");
  clear << "5";
  return static_cast<bool>(clear);
}

/// VmHWM in MiB, or −1.
double peakMemoryMib() {
  std::ifstream status("/proc/self/status");
  std::string key;
  while (status >> key) {
    if (key == "VmHWM:") {
      double kib = 0.0;
      status >> kib;
      return kib / 1024.0;
    }
    std::getline(status, key);
  }
  return -1.0;
}

void BM_CostCurve(benchmark::State& state) {
  const char* modality = kModalities[static_cast<std::size_t>(state.range(0))];
  const Curve& curve = kCurves[static_cast<std::size_t>(state.range(1))];
  const long value = curve.values[static_cast<std::size_t>(state.range(2))];
  state.SetLabel(fmt::format("{}/{}={}", modality, curve.parameter, value));
  hscot::CellConfig config = hscot::parseCellConfig(cellText(modality, curve, value), "cost curve");
  config.base.threads = 1;
  const bool peakKnown = resetPeakMemory();
  for (auto _ : state) {
    const hscot::CellResult result = hscot::runCell(config);
    state.counters["family"] = result.seconds.family;
    state.counters["solve"] = result.seconds.solve;
    state.counters["candidates"] = result.seconds.candidates;
    state.counters["universe"] = result.seconds.universe;
    double learn = 0.0;
    double evaluate = 0.0;
    for (const hscot::MethodResult& method : result.methods) {
      double teach = 0.0;
      for (const hscot::MethodRun& run : method.runs) {
        teach += run.seconds.teach;
        learn += run.seconds.learn;
        evaluate += run.seconds.evaluate;
      }
      state.counters["teach_" + method.method] = teach;
    }
    state.counters["learn"] = learn;
    state.counters["evaluate"] = evaluate;
    state.counters["total"] = result.seconds.total;
    state.counters["universe_size"] = static_cast<double>(result.universe.size());
    state.counters["candidate_atoms"] = static_cast<double>(result.candidates.totalAtoms());
  }
  state.counters["peak_mib"] = peakKnown ? peakMemoryMib() : -1.0;
  state.counters["value"] = static_cast<double>(value);
}

void costCurveArguments(benchmark::internal::Benchmark* b) {
  for (long m = 0; m < static_cast<long>(kModalities.size()); ++m)
    for (long c = 0; c < static_cast<long>(kCurves.size()); ++c)
      for (long v = 0; v < static_cast<long>(kCurves[0].values.size()); ++v) b->Args({m, c, v});
}
BENCHMARK(BM_CostCurve)->Apply(costCurveArguments)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace
