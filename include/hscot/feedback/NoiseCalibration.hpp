#pragma once
// Noise calibration: how noisy a respondent is, estimated from their binary answers given a reward w, for the two
// noisy teacher models of feedback/TeacherModel.hpp (docs/queries.md "Noise of a respondent").
//
// Each answer used is a preference "chosen ≻ other" with its row v_i = Φ(chosen) − Φ(other) (a comparison answered
// A or B) and its gain g_i = w·v_i under w. Answers with g_i = 0 (a tie under w) say nothing about either model and
// are not used.
//
// boltzmann:β   P(answer i) = σ(β g_i) (feedback/Teacher.hpp, the Bradley–Terry likelihood the simulated teacher
//               samples and the Bayesian learner scores), so ℓ(β) = Σ_i log σ(β g_i) (logLogistic). ℓ is concave in β
//               (log σ is concave, β g_i linear in β), hence unimodal in t = log β: β̂ maximises it by golden-section
//               search on t over [β_lo, β_hi] = [10⁻³, 10³]/m, m the median |g_i| (so β·|g| spans 10⁻³ … 10³).
//               The 95% interval is the profile-likelihood one, {β : ℓ(β̂) − ℓ(β) ≤ χ²₁,₀.₉₅ / 2 = 1.92}, each bound
//               found by bisection on t (ℓ is monotone on either side of β̂). A side on which ℓ does not drop by 1.92
//               inside the range is open: the bound is the range's edge and `lowOpen`/`highOpen` says so. With no
//               disagreeing answer (every g_i > 0) ℓ rises towards 0 as β → ∞: β̂ is β_hi and only the lower bound
//               says anything.
// mistake:p     the rational answer sign(g_i), flipped with probability p: the k disagreeing answers (g_i < 0) of n
//               are Binomial(n, p), p̂ = k/n, and the 95% interval is Wilson's score interval
//               (p̂ + z²/2n ± z √(p̂(1 − p̂)/n + z²/4n²)) / (1 + z²/n), z = 1.96.
//
// β multiplies return gaps, so it is in the units of w: the simulated teacher uses w* as given (its β is recovered
// from w*), and a learned ŵ is taken at unit norm (the Bayesian learner's convention, learning/BayesianLearner.hpp).

#include "hscot/feedback/TeacherModel.hpp"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <optional>
#include <span>
#include <string>

namespace hscot {

/// ℓ drop of the 95% profile-likelihood interval: χ²₁ at 0.95 over 2.
inline constexpr double kProfileLikelihoodDrop = 1.920729410347062;
/// β·median|g| at the ends of the search range.
inline constexpr double kBetaRangeLow = 1e-3;
inline constexpr double kBetaRangeHigh = 1e3;

struct NoiseEstimate {
  TeacherModelKind model = TeacherModelKind::Boltzmann;  ///< Boltzmann (β) or Mistake (p)
  double estimate = 0.0;
  double low = 0.0;   ///< 95% interval
  double high = 0.0;
  bool lowOpen = false;   ///< β only: ℓ does not drop by 1.92 below β̂ inside the range (low is the range's edge)
  bool highOpen = false;  ///< β only: the same above β̂
  std::size_t answersUsed = 0;  ///< answers with g ≠ 0
  std::size_t disagreeing = 0;  ///< of them, with g < 0
};

/// ℓ(β) = Σ_i log σ(β g_i) over the gains (a zero gain adds log ½ for every β).
[[nodiscard]] double boltzmannLogLikelihood(double beta, std::span<const double> gains);

/// β̂ and its profile-likelihood interval (header comment). Throws std::invalid_argument with a one-line message when
/// no gain is non-zero, or for a non-finite gain.
[[nodiscard]] NoiseEstimate estimateBoltzmannBeta(std::span<const double> gains);

/// p̂ = k/n and its Wilson interval (header comment). Throws as estimateBoltzmannBeta.
[[nodiscard]] NoiseEstimate estimateMistakeRate(std::span<const double> gains);

/// {"model", "estimate", "interval_low", "interval_high", ("low_open", "high_open" for β), "answers_used",
/// "disagreeing"}.
[[nodiscard]] nlohmann::ordered_json toJson(const NoiseEstimate& estimate);

/// Both estimates from the same answers, against a named reward: "true_reward" (w*) or "learned" (ŵ / ‖ŵ‖).
struct NoiseCalibration {
  std::string against;
  std::size_t answers = 0;  ///< binary answers offered (ties under the reward included)
  std::optional<NoiseEstimate> boltzmann;
  std::optional<NoiseEstimate> mistake;
  std::string unavailable;  ///< why there is no estimate (no usable answer), else empty
};

/// Both estimates; no usable gain gives no estimates and the reason in `unavailable` (no throw).
[[nodiscard]] NoiseCalibration calibrateNoise(std::span<const double> gains, std::string against);

/// {"against", "answers", "boltzmann", "mistake"} or {"against", "answers", "unavailable"}.
[[nodiscard]] nlohmann::ordered_json toJson(const NoiseCalibration& calibration);

/// "β = 4.9 [3.1, 8.2]" / "p = 0.1 [0.04, 0.21]" (an open side: "≤"/"≥" instead of the edge).
[[nodiscard]] std::string summary(const NoiseEstimate& estimate);

}  // namespace hscot
