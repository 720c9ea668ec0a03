#pragma once
// The reward-rational teacher (paper §2.2; Jeon et al. 2020): a choice c is made with probability
// P(c | w*, β) ∝ exp(β r_{w*}(c)), with one rationality β per modality. β = +∞ is the rational teacher, who picks
// the better option and states no preference between exactly equal ones. The likelihoods, as small free functions:
//
//   demonstration at s:        P(a | s) = exp(β Q*(s,a)) / Σ_b exp(β Q*(s,b))             (softmax over actions)
//   comparison a vs b:         P(a ≻ b) = σ(β (R(a) − R(b)))                               (Bradley–Terry)
//   correction ξ_corr vs ξ_R:  P(ξ_corr ≻ ξ_R) = σ(β (R(ξ_corr) − R(ξ_R)))                 (Bradley–Terry)
//   E-stop at t:               P(off) = σ(β (R(ξ_halted) − R(ξ_R)))                        (halt versus continue)
//
// with σ(x) = 1 / (1 + e^{−x}). Every function is stable for any β·Δ: σ is evaluated from e^{−|x|} ≤ 1, the
// softmax from exp(β (q_a − max q)) ≤ 1, so nothing overflows; β = +∞ is handled exactly, never as ∞·0.

#include "hscot/core/Rng.hpp"
#include "hscot/core/Types.hpp"

#include <span>
#include <vector>

namespace hscot {

/// True for the rational teacher, β = +∞.
[[nodiscard]] bool isRationalTeacher(double beta);

/// σ(x) = 1 / (1 + e^{−x}), exact to rounding for every finite x and 0 / 1 at ∓∞.
[[nodiscard]] double logistic(double x);

/// log σ(x), stable for every x: −log1p(e^{−x}) for x ≥ 0, x − log1p(e^{x}) below. With x = β·gain it is the log of
/// preferenceProbability, the Bradley–Terry log-likelihood of the Bayesian learner (learning/BayesianLearner.cpp) and
/// of noise calibration (feedback/NoiseCalibration.hpp).
[[nodiscard]] double logLogistic(double x);

/// P(first ≻ second) = σ(β·gain) with gain = R(first) − R(second). β = +∞: 1 if gain > 0, 0 if gain < 0, 1/2 at an
/// exact tie. Throws for β < 0 or NaN, or a NaN gain.
[[nodiscard]] double preferenceProbability(double beta, double gain);

/// softmax(β·values): p_a = exp(β (v_a − max v)) / Σ_b exp(β (v_b − max v)). β = +∞: uniform over the entries equal
/// to the maximum. Throws for an empty or non-finite `values` or a bad β.
[[nodiscard]] std::vector<double> boltzmannProbabilities(double beta, std::span<const double> values);

/// A Plackett–Luce order of the options with `values` (positions 0..n−1, best first): the first with probability
/// boltzmannProbabilities(β, values), then the next among the rest, …; one Rng::categorical per place (rankings:
/// src/feedback/Ranking.cpp, src/queries/RankingQuestion.cpp).
[[nodiscard]] std::vector<int> samplePlackettLuceOrder(double beta, std::span<const double> values, Rng& rng);

/// The teacher's answer to a binary query "first or second?".
enum class BinaryChoice { First, Second, Indifferent };

/// Samples a binary answer. Rational: First if gain > 0, Second if gain < 0, Indifferent if gain == 0, drawing no
/// number. Boltzmann (finite β): one Rng::uniform u, First iff u < σ(β·gain); never Indifferent.
[[nodiscard]] BinaryChoice sampleBinaryChoice(double beta, double gain, Rng& rng);

/// The demonstrator's action at a state with action values q (A entries) and tied optimal actions `optimal`.
/// Rational: uniform among `optimal` (one Rng::below when there are several, none for one). Boltzmann: one draw
/// from boltzmannProbabilities(β, q).
[[nodiscard]] ActionId sampleDemonstratorAction(double beta, std::span<const double> q,
                                                std::span<const ActionId> optimal, Rng& rng);

}  // namespace hscot
