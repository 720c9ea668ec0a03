// Noise calibration (include/hscot/feedback/NoiseCalibration.hpp: the likelihoods, the search and the intervals).

#include "hscot/feedback/NoiseCalibration.hpp"

#include "hscot/core/Error.hpp"
#include "hscot/feedback/Teacher.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string_view>
#include <utility>
#include <vector>

namespace hscot {
namespace noise_calibration {

constexpr int kGoldenSteps = 100;    // the bracket on t (log 10⁶ ≈ 13.8 wide) shrinks by 0.618 a step: < 1e-19
constexpr int kBisectionSteps = 60;  // on t, from a bracket ≤ 13.8 wide: < 1e-16
constexpr double kWilsonZ = 1.959963984540054;  // the standard normal's 97.5% quantile

/// The non-zero gains; throws for none or a non-finite one.
std::vector<double> usedGains(std::span<const double> gains, std::string_view what) {
  std::vector<double> used;
  for (const double g : gains) {
    if (!std::isfinite(g)) throwInvalid("{}: a return gap is {}, expected a finite number", what, g);
    if (g != 0.0) used.push_back(g);
  }
  if (used.empty())
    throwInvalid("{}: no answer states a preference under the reward ({} answers, all ties), so there is nothing to "
                 "estimate from",
                 what, gains.size());
  return used;
}

/// Bisection on t for the point between `inside` (ℓ ≥ target) and `outside` (ℓ < target).
template <typename F>
double crossing(const F& logLikelihoodAt, double inside, double outside, double target) {
  for (int i = 0; i < kBisectionSteps; ++i) {
    const double mid = 0.5 * (inside + outside);
    (logLikelihoodAt(mid) >= target ? inside : outside) = mid;
  }
  return 0.5 * (inside + outside);
}

}  // namespace noise_calibration

double boltzmannLogLikelihood(double beta, std::span<const double> gains) {
  double total = 0.0;
  for (const double g : gains) total += logLogistic(beta * g);
  return total;
}

NoiseEstimate estimateBoltzmannBeta(std::span<const double> gains) {
  using namespace noise_calibration;
  const std::vector<double> used = usedGains(gains, "noise calibration (boltzmann)");
  std::vector<double> sizes;
  for (const double g : used) sizes.push_back(std::abs(g));
  std::nth_element(sizes.begin(), sizes.begin() + static_cast<std::ptrdiff_t>(sizes.size() / 2), sizes.end());
  const double m = sizes[sizes.size() / 2];
  const double tLow = std::log(kBetaRangeLow / m);
  const double tHigh = std::log(kBetaRangeHigh / m);
  const auto at = [&](double t) { return boltzmannLogLikelihood(std::exp(t), used); };

  // Golden-section search for the maximum of the unimodal ℓ(e^t) on [tLow, tHigh].
  const double phi = (std::sqrt(5.0) - 1.0) / 2.0;
  double a = tLow, b = tHigh;
  double c = b - phi * (b - a), d = a + phi * (b - a);
  double fc = at(c), fd = at(d);
  for (int i = 0; i < kGoldenSteps; ++i) {
    if (fc >= fd) {
      b = d, d = c, fd = fc;
      c = b - phi * (b - a), fc = at(c);
    } else {
      a = c, c = d, fc = fd;
      d = a + phi * (b - a), fd = at(d);
    }
  }
  // The ends are candidates too (ℓ monotone over the whole range: no disagreement, or only disagreements).
  const double atLow = at(tLow), atHigh = at(tHigh);
  double tHat = 0.5 * (a + b), atHat = at(tHat);
  for (const auto& [t, value] : {std::pair{tLow, atLow}, std::pair{tHigh, atHigh}})
    if (value > atHat) tHat = t, atHat = value;

  NoiseEstimate e;
  e.model = TeacherModelKind::Boltzmann;
  e.estimate = std::exp(tHat);
  e.answersUsed = used.size();
  e.disagreeing = static_cast<std::size_t>(std::ranges::count_if(used, [](double g) { return g < 0.0; }));
  const double target = atHat - kProfileLikelihoodDrop;
  e.lowOpen = atLow >= target;
  e.highOpen = atHigh >= target;
  e.low = std::exp(e.lowOpen ? tLow : crossing(at, tHat, tLow, target));
  e.high = std::exp(e.highOpen ? tHigh : crossing(at, tHat, tHigh, target));
  return e;
}

NoiseEstimate estimateMistakeRate(std::span<const double> gains) {
  using namespace noise_calibration;
  const std::vector<double> used = usedGains(gains, "noise calibration (mistake)");
  NoiseEstimate e;
  e.model = TeacherModelKind::Mistake;
  e.answersUsed = used.size();
  e.disagreeing = static_cast<std::size_t>(std::ranges::count_if(used, [](double g) { return g < 0.0; }));
  const auto n = static_cast<double>(e.answersUsed);
  const double p = static_cast<double>(e.disagreeing) / n;
  const double z2 = kWilsonZ * kWilsonZ;
  const double centre = (p + z2 / (2.0 * n)) / (1.0 + z2 / n);
  const double half = kWilsonZ * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n)) / (1.0 + z2 / n);
  e.estimate = p;
  e.low = std::max(0.0, centre - half);
  e.high = std::min(1.0, centre + half);
  return e;
}

nlohmann::ordered_json toJson(const NoiseEstimate& e) {
  nlohmann::ordered_json out;
  out["model"] = std::string(teacherModelName(e.model));
  out["estimate"] = e.estimate;
  out["interval_low"] = e.low;
  out["interval_high"] = e.high;
  if (e.model == TeacherModelKind::Boltzmann) {
    out["low_open"] = e.lowOpen;
    out["high_open"] = e.highOpen;
  }
  out["answers_used"] = e.answersUsed;
  out["disagreeing"] = e.disagreeing;
  return out;
}

NoiseCalibration calibrateNoise(std::span<const double> gains, std::string against) {
  NoiseCalibration c;
  c.against = std::move(against);
  c.answers = gains.size();
  if (std::ranges::none_of(gains, [](double g) { return g != 0.0; })) {
    c.unavailable = gains.empty() ? "no comparison answered A or B" : "every comparison answered is a tie under the reward";
    return c;
  }
  c.boltzmann = estimateBoltzmannBeta(gains);
  c.mistake = estimateMistakeRate(gains);
  return c;
}

nlohmann::ordered_json toJson(const NoiseCalibration& c) {
  nlohmann::ordered_json out;
  out["against"] = c.against;
  out["answers"] = c.answers;
  if (!c.unavailable.empty()) {
    out["unavailable"] = c.unavailable;
    return out;
  }
  out["answers_used"] = c.boltzmann->answersUsed;
  out["boltzmann"] = toJson(*c.boltzmann);
  out["mistake"] = toJson(*c.mistake);
  return out;
}

std::string summary(const NoiseEstimate& e) {
  if (e.model == TeacherModelKind::Mistake) return fmt::format("p = {:.3g} [{:.3g}, {:.3g}]", e.estimate, e.low, e.high);
  if (e.highOpen) return fmt::format("β ≥ {:.3g} (no upper bound: too few disagreements)", e.low);
  return fmt::format("β = {:.3g} [{}{:.3g}, {:.3g}]", e.estimate, e.lowOpen ? "≤" : "", e.low, e.high);
}

}  // namespace hscot
