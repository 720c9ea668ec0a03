// Implication HSCOT and the constraint universe as the feature dimension grows: the GridWorld comparison cell of
// configs/scale/gridworld-d12.toml and -d16.toml (50 layouts, 10,000 candidates, d colours).
//   BM_ImplicationTeacherD12/D16  teachHscotByImplication on the cell's candidates and universe (CLP, one object)
//   BM_UniverseD12/D16            buildConstraintUniverse on the same candidates (redundancy removal, twice: all rows
//                                 and the comparison rows alone)
// The candidates are generated once per dimension, outside the timed region (runCell with HSCOT only). Counters:
// |U|, the LPs per call, and the teacher's atoms.
#include "hscot/lp/LpBackends.hpp"
#include "hscot/run/CellRun.hpp"
#include "hscot/teaching/ImplicationHscot.hpp"

#include <benchmark/benchmark.h>

#include <map>
#include <string>

namespace {

const hscot::CellResult& scaleCell(int colours) {
  static std::map<int, hscot::CellResult> cells;
  auto it = cells.find(colours);
  if (it == cells.end()) {
    const std::string text = "[environment]\nfamily = \"gridworld\"\ncolors = " + std::to_string(colours) +
                             "\nseed = 1337\n[feedback]\nmodalities = [\"comparison\"]\ntrajs_per_state = 500\n"
                             "max_horizon = 150\ntotal_budget = 10000\n[teaching]\nmethods = [\"hscot\"]\n";
    hscot::CellConfig config = hscot::parseCellConfig(text, "implication-bench");
    config.base.threads = 1;
    it = cells.emplace(colours, hscot::runCell(config)).first;
  }
  return it->second;
}

void runImplicationTeacher(benchmark::State& state, int colours) {
  const hscot::CellResult& cell = scaleCell(colours);
  const auto solver = hscot::makeDefaultLpSolver();
  hscot::ImplicationHscotResult result;
  for (auto _ : state) {
    result = hscot::teachHscotByImplication(cell.candidates, cell.universe, *solver);
    benchmark::DoNotOptimize(result);
  }
  state.counters["universe"] = static_cast<double>(cell.universe.size());
  state.counters["lps"] = static_cast<double>(result.lpsSolved);
  state.counters["atoms"] = static_cast<double>(result.teaching.size());
  state.counters["before_pruning"] = static_cast<double>(result.beforePruning.size());
}

void runUniverse(benchmark::State& state, int colours) {
  const hscot::CellResult& cell = scaleCell(colours);
  const auto solver = hscot::makeDefaultLpSolver();
  std::size_t size = 0, lps = 0;
  for (auto _ : state) {
    const hscot::ConstraintUniverse universe = hscot::buildConstraintUniverse(cell.candidates, colours, *solver);
    size = universe.size();
    lps = universe.redundancy.lpsSolved;
    benchmark::DoNotOptimize(size);
  }
  state.counters["universe"] = static_cast<double>(size);
  state.counters["lps"] = static_cast<double>(lps);
}

void BM_ImplicationTeacherD12(benchmark::State& state) { runImplicationTeacher(state, 12); }
BENCHMARK(BM_ImplicationTeacherD12)->Unit(benchmark::kMillisecond);

void BM_ImplicationTeacherD16(benchmark::State& state) { runImplicationTeacher(state, 16); }
BENCHMARK(BM_ImplicationTeacherD16)->Unit(benchmark::kMillisecond);

void BM_UniverseD12(benchmark::State& state) { runUniverse(state, 12); }
BENCHMARK(BM_UniverseD12)->Unit(benchmark::kMillisecond);

void BM_UniverseD16(benchmark::State& state) { runUniverse(state, 16); }
BENCHMARK(BM_UniverseD16)->Unit(benchmark::kMillisecond);

}  // namespace
