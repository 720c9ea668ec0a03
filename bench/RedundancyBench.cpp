// Redundancy removal benchmarks (removeRedundantRows with the CLP backend, one solver object per benchmark).
//   BM_RedundancyRandom4d        10^4 random unit rows in d = 4, consistent with a reward w* (v·w* > 0, i.e. uniform
//                                on a hemisphere), the shape of preference constraints          (target ≪ 0.1 s)
//   BM_RedundancyRandom6d        10^3 such rows in d = 6
//   BM_RedundancyRandom4dSphere  10^4 unit rows uniform on the whole sphere in d = 4: the cone is {0} (empty
//                                interior; every row is an implicit equality)
//   BM_RedundancyRandom4dLpOnly  as BM_RedundancyRandom4d with 10^3 rows and the extreme-ray prefilter off (one LP per
//                                row: what the prefilter saves)
//   BM_RedundancyCap6d           10^3 rows uniform in a 60° cap around w* in d = 6: a hard, output-heavy case
//                                (about a quarter of the rows are facets)
// Row generation is outside the timed region; counters report the kept rows and the LPs per call.
#include "hscot/constraints/Redundancy.hpp"
#include "hscot/core/Rng.hpp"
#include "hscot/lp/LpBackends.hpp"

#include <benchmark/benchmark.h>

namespace {

/// n unit rows in d dimensions, uniform on the sphere, on the hemisphere v·a ≥ 0, or on the cap v·a ≥ cos 60°
/// around a random axis a.
enum class Spread { Sphere, Hemisphere, Cap60 };

hscot::Matrix randomRows(std::uint64_t seed, Eigen::Index n, Eigen::Index d, Spread spread) {
  hscot::Rng rng = hscot::Rng(seed).child("redundancy-bench", {static_cast<std::uint64_t>(n), static_cast<std::uint64_t>(d)});
  hscot::Vector axis(d);
  for (Eigen::Index j = 0; j < d; ++j) axis(j) = rng.normal();
  axis.normalize();
  hscot::Matrix V(n, d);
  for (Eigen::Index i = 0; i < n;) {
    hscot::Vector v(d);
    for (Eigen::Index j = 0; j < d; ++j) v(j) = rng.normal();
    v.normalize();
    if (spread == Spread::Hemisphere && v.dot(axis) < 0.0) v = -v;
    if (spread == Spread::Cap60 && v.dot(axis) < 0.5) continue;  // rejection sampling
    V.row(i++) = v.transpose();
  }
  return V;
}

void run(benchmark::State& state, const hscot::Matrix& V, const hscot::RedundancyOptions& options = {}) {
  const auto solver = hscot::makeDefaultLpSolver();
  hscot::RedundancyResult result;
  for (auto _ : state) {
    result = hscot::removeRedundantRows(V, *solver, options);
    benchmark::DoNotOptimize(result);
  }
  state.counters["rows"] = static_cast<double>(V.rows());
  state.counters["kept"] = static_cast<double>(result.keptRows);
  state.counters["lps"] = static_cast<double>(result.lpsSolved);
  state.counters["rayDecisions"] = static_cast<double>(result.rayDecisions);
}

void BM_RedundancyRandom4d(benchmark::State& state) { run(state, randomRows(1337, 10000, 4, Spread::Hemisphere)); }
BENCHMARK(BM_RedundancyRandom4d)->Unit(benchmark::kMillisecond);

void BM_RedundancyRandom6d(benchmark::State& state) { run(state, randomRows(1337, 1000, 6, Spread::Hemisphere)); }
BENCHMARK(BM_RedundancyRandom6d)->Unit(benchmark::kMillisecond);

void BM_RedundancyRandom4dSphere(benchmark::State& state) { run(state, randomRows(1337, 10000, 4, Spread::Sphere)); }
BENCHMARK(BM_RedundancyRandom4dSphere)->Unit(benchmark::kMillisecond);

void BM_RedundancyRandom4dLpOnly(benchmark::State& state) {
  hscot::RedundancyOptions options;
  options.useExtremeRays = false;
  run(state, randomRows(1337, 1000, 4, Spread::Hemisphere), options);
}
BENCHMARK(BM_RedundancyRandom4dLpOnly)->Unit(benchmark::kMillisecond);

void BM_RedundancyCap6d(benchmark::State& state) { run(state, randomRows(1337, 1000, 6, Spread::Cap60)); }
BENCHMARK(BM_RedundancyCap6d)->Unit(benchmark::kMillisecond);

}  // namespace
