#include "hscot/analysis/VolumeValidation.hpp"

#include "AnalysisJson.hpp"
#include "hscot/analysis/Gbec.hpp"
#include "hscot/core/CsvField.hpp"
#include "hscot/core/Error.hpp"
#include "hscot/core/Stopwatch.hpp"
#include "hscot/env/Registry.hpp"
#include "hscot/env/SolvedFamily.hpp"
#include "hscot/lp/LpBackends.hpp"

#include <chrono>
#include <cmath>
#include <numbers>

namespace hscot {
namespace {

using analysis_detail::Json;

double exactIfLowDimensional(const Matrix& V) {
  if (V.cols() == 2) return coneVolume2d(V).value;
  if (V.cols() == 3) return coneVolume3d(V).value;
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

double cubeConeVolume(int dimension, double theta) {
  if (dimension < 2) throwInvalid("cubeConeVolume: dimension {} must be at least 2", dimension);
  const double t = std::tan(theta);
  const auto f = [&](double x) {
    return std::exp(-0.5 * x * x) / std::sqrt(2.0 * std::numbers::pi) * std::pow(std::erf(x * t / std::sqrt(2.0)), dimension - 1);
  };
  constexpr int kPanels = 20'000;
  constexpr double kUpper = 40.0;
  const double h = kUpper / kPanels;
  double sum = f(0.0) + f(kUpper);
  for (int i = 1; i < kPanels; ++i) sum += (i % 2 ? 4.0 : 2.0) * f(i * h);
  return sum * h / 3.0;
}

Matrix cubeConeRows(int dimension, double theta) {
  if (dimension < 2) throwInvalid("cubeConeRows: dimension {} must be at least 2", dimension);
  Matrix V = Matrix::Zero(2 * (dimension - 1), dimension);
  for (int j = 1; j < dimension; ++j)
    for (int sign = 0; sign < 2; ++sign) {
      const Eigen::Index r = 2 * (j - 1) + sign;
      V(r, 0) = std::sin(theta);
      V(r, j) = (sign ? -1.0 : 1.0) * std::cos(theta);
    }
  return V;
}

VolumeValidationResult runVolumeValidation(const VolumeValidationOptions& options) {
  if (options.randomCones < 0) throwInvalid("volume: randomCones {} must be non-negative", options.randomCones);
  VolumeValidationResult result;
  result.options = options;
  const Rng root(options.seed);
  const auto solver = makeDefaultLpSolver();
  std::uint64_t index = 0;
  const auto run = [&](std::string name, const Matrix& V, double reference, std::string kind) {
    VolumeCase c;
    c.name = std::move(name);
    c.dimension = static_cast<int>(V.cols());
    c.rows = static_cast<int>(V.rows());
    c.reference = reference;
    c.referenceKind = std::move(kind);
    Rng sampling = root.child("volume-sampling", {index});
    Rng walk = root.child("volume-walk", {index});
    ++index;
    auto start = StopwatchClock::now();
    c.sampling = samplingConeVolume(V, *solver, sampling, options.sampling);
    c.samplingSeconds = secondsSince(start);
    start = StopwatchClock::now();
    c.hitAndRun = hitAndRunConeVolume(V, *solver, walk, options.hitAndRun);
    c.hitAndRunSeconds = secondsSince(start);
    result.cases.push_back(std::move(c));
  };
  for (int d = 2; d <= 6; ++d) {
    Matrix half = Matrix::Zero(1, d);
    half(0, 0) = 1.0;
    run(fmt::format("half-space d={}", d), half, 0.5, "closed form");
    run(fmt::format("orthant d={}", d), Matrix::Identity(d, d), std::ldexp(1.0, -d), "closed form");
  }
  for (int d = 2; d <= 3; ++d)
    for (int i = 0; i < options.randomCones; ++i) {
      Rng stream = root.child("random-cone", {static_cast<std::uint64_t>(d), static_cast<std::uint64_t>(i)});
      const int m = 2 + static_cast<int>(stream.below(5));
      Vector c(d);
      for (Eigen::Index j = 0; j < d; ++j) c(j) = stream.normal();
      Matrix V(m, d);
      for (int r = 0; r < m; ++r) {
        for (Eigen::Index j = 0; j < d; ++j) V(r, j) = stream.normal();
        V.row(r) /= V.row(r).norm();
        if (V.row(r).dot(c) < 0.0) V.row(r) *= -1.0;
      }
      run(fmt::format("random d={} m={} #{}", d, m, i), V, exactIfLowDimensional(V), "exact");
    }
  for (int d = 4; d <= 6; ++d) {
    const double theta = 0.15;
    run(fmt::format("thin cube d={} theta={}", d, theta), cubeConeRows(d, theta), cubeConeVolume(d, theta), "quadrature");
  }
  if (options.gbecs)
    for (const char* family : {"gridworld", "lavaworld"}) {
      const EnvironmentFamily f = makeEnvironmentFamily(family, options.seed);
      EnvironmentFamily first = f;
      first.mdps.erase(first.mdps.begin() + 1, first.mdps.end());
      first.layouts.clear();
      const std::vector<SolvedEnvironment> solved = solveFamily(first, 1);
      const Gbec gbec = optimalDemonstrationGbec(first.mdps[0], solved[0], f.trueReward, *solver);
      run(fmt::format("{} env 0 gBEC", family), gbec.keptRows, std::numeric_limits<double>::quiet_NaN(), "none");
    }
  return result;
}

nlohmann::ordered_json toJson(const VolumeValidationResult& result) {
  using analysis_detail::number;
  Json j;
  j["analysis"] = "volume";
  j["seed"] = result.options.seed;
  Json cases = Json::array();
  for (const VolumeCase& c : result.cases) {
    Json cj;
    cj["name"] = c.name;
    cj["d"] = c.dimension;
    cj["rows"] = c.rows;
    cj["reference"] = number(c.reference);
    cj["reference_kind"] = c.referenceKind;
    cj["sampling"] = analysis_detail::toJson(c.sampling);
    cj["hit_and_run"] = analysis_detail::toJson(c.hitAndRun);
    cj["sampling_agrees"] = std::isfinite(c.reference) ? Json(c.sampling.contains(c.reference)) : Json(nullptr);
    cj["hit_and_run_agrees"] = std::isfinite(c.reference) ? Json(c.hitAndRun.contains(c.reference)) : Json(nullptr);
    cases.push_back(cj);
  }
  j["cases"] = cases;
  return j;
}

std::string toCsv(const VolumeValidationResult& result) {
  using analysis_detail::csvNumber;
  std::string out =
      "case,d,rows,reference,sampling,sampling_lower,sampling_upper,sampling_status,hit_and_run,har_lower,har_upper,"
      "har_status\n";
  for (const VolumeCase& c : result.cases)
    out += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{}\n", quotedCsvField(c.name), c.dimension, c.rows,
                       csvNumber(c.reference), csvNumber(c.sampling.value), csvNumber(c.sampling.lower),
                       csvNumber(c.sampling.upper), toString(c.sampling.status), csvNumber(c.hitAndRun.value),
                       csvNumber(c.hitAndRun.lower), csvNumber(c.hitAndRun.upper), toString(c.hitAndRun.status));
  return out;
}

}  // namespace hscot
