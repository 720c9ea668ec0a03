#pragma once
// The Bayesian learner (`learner.objective = "bayesian"`): the posterior over reward directions under a Boltzmann
// teacher, sampled by Markov chain Monte Carlo, for teachers that make mistakes.
//
// Prior: uniform on the unit sphere ‖w‖₂ = 1 (only directions matter). Likelihood, one factor per atom of D, with β
// the rationality the learner assumes (LearnerOptions::bayesBeta, for a reward of norm 1) and the atom's rows v as
// the teacher gave them (return and action-value gaps, not normalised; LearnerEntry::atomRows), read as the atom's
// modality says (feedback/Modality.hpp ModalityLikelihood):
//   demonstration (rows v_b = ψ(s,a*) − ψ(s,b))   log P = −log(1 + Σ_b exp(−β w·v_b))
//       BIRL's action likelihood exp(β Q_w(s,a*)) / Σ_c exp(β Q_w(s,c)) with Q_w(s,·) = w·ψ(s,·) the values under w of
//       the demonstrator's successor features (the rows carry nothing else; Ramachandran & Amir 2007 re-solve the MDP
//       for every w). An atom of several states is read as one choice among all its alternatives.
//   comparison, E-stop, correction                  log P = Σ_rows log σ(β w·v)
//       Bradley–Terry on the preferred-minus-other row: the comparison's two trajectories, the halted against the
//       full rollout, the correction against the original (an "equal" answer's pair v, −v gives log σ(x) + log σ(−x),
//       largest at w·v = 0).
//   ranking (rows v_i = Φ(τ_i) − Φ(τ_{i+1}), best first)   log P = Σ_i −log(1 + Σ_{j>i} exp(−β w·(v_i + … + v_{j−1})))
//       Plackett–Luce: the best of the K, then the best of the rest, …; β w·(v_i + … + v_{j−1}) = β(R_i − R_j).
// (With sources empty, every row is one Bradley–Terry factor.) A teacher who makes mistakes regardless of the gap
// (mistake:p) is not Boltzmann: a wrong answer with a large gap is a confident one to Bradley–Terry. With a mistake
// rate ε (LearnerOptions::bayesMistakeRate, default 0) every factor's probability P becomes ε/m + (1 − ε) P over its
// m possible answers (2 for a row, the actions for a demonstration, the options still unplaced at each stage of a
// ranking): any answer may be a uniform mistake.
//
// Sampler: random-walk Metropolis on the sphere, w' = (w + s ε)/‖w + s ε‖ with ε ~ N(0, I_d): the proposal density is
// a function of the angle between w and w' alone, hence symmetric, and w' is accepted with probability
// min(1, exp(ℓ(w') − ℓ(w))). C chains (bayesChains), chain c on the stream Rng(seed).child("chain", {c}), starting at
// the direction of Σ_i v̂_i (the rows' mean direction; e_1 when that is 0) perturbed by 0.5 ε. Burn-in (bayesBurnIn
// steps) tunes s every 50 steps towards an acceptance rate of 0.3 (s ← s·exp(rate − 0.3), within [1e-4, 2]); then
// bayesSamples steps per chain are kept with s fixed. Chains run in parallel and are merged in chain order, so the
// samples are the same at any thread count.
//
// Reported (LearnerResult::posterior): the samples' mean m (‖m‖₂ ≤ 1, the mean resultant length: near 1 when the
// posterior is concentrated), ŵ = m/‖m‖₁ (the posterior mean direction; status Posterior), the MAP sample (the
// kept sample of highest likelihood, first in chain order among equals), the 90% credible angle (90% of the samples
// lie within it of ŵ) and the acceptance rate. margin and violatedRows are ŵ's on D's unit rows, as for every learner.

#include "hscot/learning/MaxMarginLearner.hpp"

#include <span>

namespace hscot {

struct LearnerInput;
struct LearnerEntry;

/// Bounds of the chain settings (so that a config cannot ask for unbounded memory): β, chains, and draws (samples ×
/// chains, and burn-in steps per chain).
inline constexpr double kMaxBayesBeta = 1e6;
inline constexpr int kMaxBayesChains = 64;
inline constexpr long long kMaxBayesDraws = 1'000'000;

/// The posterior fit of the input (the header comment). Throws std::invalid_argument for rows without columns, a
/// non-finite entry, sources of the wrong length, or chain settings out of range.
[[nodiscard]] LearnerResult learnBayesian(const LearnerInput& input, const LearnerOptions& options = {});

/// ℓ(w), the log-likelihood the sampler uses (the header comment), of the direction w/‖w‖₂ with the input's rows and
/// sources, β = options.bayesBeta and ε = options.bayesMistakeRate.
[[nodiscard]] double bayesianLogLikelihood(const LearnerInput& input, const Vector& w, const LearnerOptions& options);

/// "bayesian" in the learner registry (learning/LearnerRegistry.hpp).
[[nodiscard]] LearnerEntry bayesianLearner();

}  // namespace hscot
