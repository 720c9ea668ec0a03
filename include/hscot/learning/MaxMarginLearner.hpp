#pragma once
// Reward learning from a teaching set D by a linear program (the paper's max-margin IRL, §7 "Reward Learning").
//
// Input: the rows of D as an n × d matrix V; row v_i means w·v_i ≥ 0. Every LP below sees the unit rows
// v̂_i = v_i/‖v_i‖₂ (rows with ‖v_i‖₂ < tolerance::kZeroRow constrain nothing and are dropped), so all margins are
// comparable and lie in [−1, 1] on the ball ‖w‖₁ ≤ 1. ‖w‖₁ ≤ 1 is written as −u_j ≤ w_j ≤ u_j, Σ_j u_j ≤ 1.
//
// Objectives (LearnerObjective; § below: docs/reference-behaviour.md):
//   MaxMargin (default, the paper's)   maximise t   s.t. v̂_i·w ≥ t ∀i,  ‖w‖₁ ≤ 1.
//   ReferenceMeanMargin (the authors'  maximise (1/n) Σ_i v̂_i·w   s.t. v̂_i·w ≥ ε ∀i,  ‖w‖₁ ≤ 1
//     GridWorld LP, §9.1)              (their Σ_j a_j = 1 with a_j ≥ ±w_j is exactly ‖w‖₁ ≤ 1). ε = 1e-6 for HSCOT,
//                                      1e-3 for the uniform baseline (§8.2, §12.3).
//   ReferenceMaximin (the authors'     maximise m   s.t. v̂_i·w ≥ m ∀i,  m ≥ ε,  ‖w‖₁ ≤ 1;   ε = 1e-6 (§2.1, §9.2).
//     LavaWorld LP, §9.2)
// The authors return w = 0 whenever their LP is not optimal (§9.3: all Q = 0, the "always UP" policy). Here that
// happens only when asked for (LearnerOptions::referenceZeroOnFailure, status ReferenceZero); otherwise a reference
// LP that is not optimal falls back to the chain below, and `primaryFellBack` records it.
//
// The max-margin chain. t* ≥ 0 always (w = 0, t = 0 is feasible).
//   1. t* > kLearnerMargin: the rows are strictly separable, ŵ = the LP's w (‖ŵ‖₁ = 1). Status Separated.
//   2. t* ≤ kLearnerMargin: the cone C = {w : V̂w ≥ 0} has an empty interior. Its implicit equalities E (rows with
//      v̂·w = 0 on all of C) are found by Gordan's alternative, as in constraints/Redundancy: with I = the other rows,
//        either  max { t : v̂_i·w ≥ t (i ∈ I), v̂_e·w = 0 (e ∈ E), ‖w‖₁ ≤ 1 } > kLearnerMargin,
//        or      y ≥ 0, Σ y = 1, z free with Σ_I y_i v̂_i + Σ_E z_e v̂_e = 0, and every i with y_i > kEqualitySupport
//                is an implicit equality (0 = Σ y_i v̂_i·w with every term ≥ 0 on C); move them to E and repeat.
//      Each round moves at least one row. It ends with
//        a) the first LP positive: ŵ is the max-margin point of the relative interior (margin > 0 on I, 0 on E).
//           Status ZeroMarginOnly (e.g. demonstration ties v, −v: docs/reference-behaviour.md §12.7, which w* meets with
//           equality and the authors' ε > 0 excludes).
//        b) I empty and rank V̂_E < d: C is the linear subspace null(V̂_E); ŵ = a unit vector of it (the last right
//           singular vector, ‖ŵ‖₁ = 1, first non-negligible entry positive). Status ZeroMarginOnly.
//        c) rank V̂_E = d: only w = 0 satisfies every row — the rows contradict each other (a noisy teacher, an E-stop
//           of the authors' rule). Go to 3.
//   3. Soft margin (also after an LP failure):
//        maximise t − Σ_i ξ_i   s.t. v̂_i·w ≥ t − ξ_i,  ξ_i ≥ 0,  t ≥ τ,  ‖w‖₁ ≤ 1        (τ = kSoftMarginTarget)
//      For a fixed w with margins m_i the best ξ_i = (t − m_i)⁺, and the objective's slope in t is 1 − #{m_i < t}:
//      t rises until one row binds. With contradictory rows some m_i ≤ 0 < τ, so t = τ and the LP minimises the
//      hinge loss Σ_i (τ − v̂_i·w)⁺ over the ball: the total violation of the rows, each row asked to hold with the
//      small margin τ (the L1-ball-constrained homogeneous hinge-loss SVM). The floor τ > 0 is what keeps w away
//      from 0: at w = 0 the loss is nτ and its slope along Σ_i v̂_i is −‖Σ_i v̂_i‖₂², so ŵ ≠ 0 unless the unit rows
//      sum to zero (perfectly balanced contradictions, e.g. only v and −v). When the rows are separable (an LP
//      failure brought us here) the same LP is the max-margin LP with the floor τ. ŵ is rescaled to ‖ŵ‖₁ = 1
//      (only its direction matters for the greedy policy). Status SoftMargin; if ŵ is still 0, Failed.
//
// Every result reports the violated rows (v̂_i·ŵ < −kLearnerViolation·‖ŵ‖₁) and the margin min_i v̂_i·ŵ of the
// returned ŵ, so a caller never mistakes a fallback for a clean fit.
//
// Empty input (n = 0, or only zero rows): no LP is solved, ŵ = 0 (d entries), status EmptyInput — "no constraints,
// nothing learned"; callers decide what a zero reward means (with it every action ties). A matrix without columns,
// or a non-finite entry, throws std::invalid_argument naming the place.
//
// A unique ŵ (LearnerOptions::uniqueOptimum, on by default). The max-margin optimum is often not a single point
// (docs/learning.md counts the paper sweep's runs), and then the backend's vertex decides ŵ and its regret. So
// after step 1 (or 2a) ŵ is not the backend's optimal vertex but the lexicographic centre of the optimal face
//     O = { w : v̂_i·w ≥ t* (i ∈ I),  v̂_e·w = 0 (e ∈ E),  ‖w‖₁ ≤ 1 }:
// for j = 1..d in turn, c_j = the midpoint of [min w_j, max w_j] over O with w_1..w_{j−1} fixed at c_1..c_{j−1}.
// Every slice is non-empty (O is convex), so c ∈ O; every min and max is a unique number, so c is the same whatever
// optimal vertex a backend returns (to its tolerance; MaxMarginLearner.AUniqueOptimumWhateverTheBackend checks CLP
// against GLPK). For a segment, c is its midpoint. When the margin LP's duals certify that its optimum is unique
// (lp/UniqueOptimum.hpp: 2d + 1 active constraints priced above a floor), O is that point: ŵ is the vertex solved
// again from its active rows (src/learning/UniqueVertex.hpp) and no other LP runs. Otherwise the search works in
// the face's own coordinates (src/learning/OptimalFace.hpp): the rows tight on O become equalities of its affine
// hull first, so no slice is a slab as thin as the LPs' tolerance (fixing coordinates inside {margin ≥ t* − 1e-9}
// failed in 90 of the identifiability sweep's 2,100 runs). LearnerResult::faceDimension reports dim O (0: the optimum was unique).
// When an LP of the search is not optimal, ŵ stays the backend's optimum and LearnerResult::centred is false; the
// report counts such runs.
//
// Deterministic: the same V and options give the same ŵ. The reference objectives and the soft margin return the
// backend's optimum, which is deterministic for a given backend and problem (CLP: dual simplex from the loaded model).

#include "hscot/core/Tolerances.hpp"
#include "hscot/core/Types.hpp"
#include "hscot/lp/LpSolver.hpp"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <limits>
#include <string_view>
#include <vector>

namespace hscot {

enum class LearnerObjective {
  MaxMargin,            ///< the paper's max-margin LP (default)
  ReferenceMeanMargin,  ///< the authors' GridWorld LP: mean margin subject to every margin ≥ ε
  ReferenceMaximin,     ///< the authors' LavaWorld LP: max-min margin m with m ≥ ε
};

[[nodiscard]] constexpr std::string_view toString(LearnerObjective objective) {
  switch (objective) {
    case LearnerObjective::MaxMargin: return "max-margin";
    case LearnerObjective::ReferenceMeanMargin: return "reference-mean-margin";
    case LearnerObjective::ReferenceMaximin: return "reference-maximin";
  }
  return "unknown";
}

/// The authors' LP margin ε: 1e-6 (GridWorld HSCOT `--lp-epsilon`, LavaWorld `--epsilon`; docs/reference-behaviour.md
/// §1.1, §2.1, §9). Their GridWorld uniform baseline hard-codes kReferenceBaselineEpsilon (§8.2, §12.3).
inline constexpr double kReferenceEpsilon = 1e-6;
inline constexpr double kReferenceBaselineEpsilon = 1e-3;

struct LearnerOptions {
  LearnerObjective objective = LearnerObjective::MaxMargin;
  double referenceEpsilon = kReferenceEpsilon;  ///< ε of the two reference objectives (ignored by MaxMargin)
  /// The authors' rule: a reference LP that is not optimal gives ŵ = 0 (status ReferenceZero) instead of falling
  /// back. Only for reproducing their figures.
  bool referenceZeroOnFailure = false;
  double marginTolerance = tolerance::kLearnerMargin;       ///< t* above this: strictly separable
  double violationTolerance = tolerance::kLearnerViolation;  ///< v̂·ŵ < −this·‖ŵ‖₁: row violated
  double softMarginTarget = tolerance::kSoftMarginTarget;    ///< τ of the soft-margin LP, in (0, 1)
  /// Max-margin: ŵ is the centre of the optimal face (above), not the backend's optimal vertex.
  bool uniqueOptimum = true;
  /// The soft-margin learner's penalty C ≥ 1 (learning/SoftMarginLearner.hpp): at most a fraction 1/C of the rows
  /// lies inside the margin.
  double softMarginPenalty = 4.0;
  /// The Bayesian learner (learning/BayesianLearner.hpp): the rationality β it assumes of a teacher whose reward
  /// has ‖w‖₂ = 1, and its chain: samples kept per chain, burn-in steps per chain, chains.
  double bayesBeta = 10.0;
  double bayesMistakeRate = 0.0;  ///< ε: each answer a uniform mistake with this probability (0: pure Boltzmann)
  int bayesSamples = 1'000;
  int bayesBurnIn = 1'000;
  int bayesChains = 4;
  /// The robust-EM learner (learning/RobustEmLearner.hpp): the prior chance p that an answer is a mistake, the
  /// slope β of its margin likelihood (margins in units of their median |v̂·ŵ|), and its iteration bound.
  double robustMistakeRate = 0.2;
  double robustBeta = 4.0;
  int robustIterations = 20;
  /// ε of the reference objectives for a cell's uniform baseline only (learner.uniform_epsilon; the authors'
  /// GridWorld baseline hard-codes 1e-3: docs/reference-behaviour.md §8.2, §12.3). Unset: the same learner for every
  /// method. No learner reads it: the cell runner sets referenceEpsilon from it for that teacher.
  std::optional<double> uniformEpsilon{};
};

enum class LearnerStatus {
  Separated,       ///< the objective's LP was optimal with every row strictly satisfied (margin > 0)
  ZeroMarginOnly,  ///< the rows admit a non-zero w only on the boundary: ŵ ≠ 0 satisfies every row, some with equality
  /// ŵ ≠ 0 meets every row only because every row is 0 on it: ŵ lies in the lineality space L = null(V̂) of the
  /// rows' cone, the directions no row sees (a constant reward under E-stops), and the cone holds nothing outside L
  /// (C ∩ L^⊥ = {0}). The rows identify no reward direction; ŵ (a unit vector of L) is reported, never as a fit.
  NotIdentified,
  SoftMargin,      ///< the rows contradict each other (or an LP failed): soft-margin ŵ ≠ 0, see violatedRows
  ReferenceZero,   ///< referenceZeroOnFailure and the reference LP was not optimal: ŵ = 0, as the authors do
  Failed,          ///< no LP produced a non-zero w (LP failures, or contradictions balanced to Σ v̂_i = 0): ŵ = 0
  EmptyInput,      ///< no non-zero rows: nothing to learn, ŵ = 0
  Posterior,       ///< a Bayesian learner's posterior mean direction (see LearnerResult::posterior)
};

[[nodiscard]] constexpr std::string_view toString(LearnerStatus status) {
  switch (status) {
    case LearnerStatus::Separated: return "separated";
    case LearnerStatus::ZeroMarginOnly: return "zero-margin-only";
    case LearnerStatus::NotIdentified: return "not-identified";
    case LearnerStatus::SoftMargin: return "soft-margin";
    case LearnerStatus::ReferenceZero: return "reference-zero";
    case LearnerStatus::Failed: return "failed";
    case LearnerStatus::EmptyInput: return "empty-input";
    case LearnerStatus::Posterior: return "posterior";
  }
  return "unknown";
}

/// What a Bayesian learner reports besides ŵ (learning/BayesianLearner.hpp).
struct PosteriorSummary {
  Vector mean;   ///< the mean of the samples on the unit sphere (‖mean‖₂ ≤ 1); ŵ is its direction
  Vector map;    ///< the sample with the highest posterior density (‖map‖₂ = 1)
  double meanResultantLength = 0.0;  ///< ‖mean‖₂: 1 when every sample points the same way, near 0 when spread out
  double credibleAngleDegrees = 0.0;  ///< 90% of the samples lie within this angle of ŵ
  double acceptanceRate = 0.0;        ///< of the Metropolis proposals after burn-in
  std::size_t samples = 0;            ///< kept, over all chains
  std::uint64_t seed = 0;             ///< the chains' root seed
};

/// What the robust-EM learner reports besides ŵ (learning/RobustEmLearner.hpp).
struct RobustSummary {
  std::vector<std::size_t> atoms{};            ///< the atoms (answers) with a non-zero row, ascending
  std::vector<double> mistakePosterior{};      ///< per entry of atoms: P(z = mistake | ŵ) at the fixed point
  std::vector<std::size_t> distrusted{};       ///< the atoms with posterior > 1/2 (left out of the final fit)
  int iterations = 0;                          ///< E/M rounds run
  bool converged = false;                      ///< the trusted set stopped changing within the bound
  double mistakeRate = 0.0;                    ///< the prior p used
};

struct LearnerResult {
  LearnerStatus status = LearnerStatus::EmptyInput;
  Vector weights;  ///< ŵ, d entries (0 for ReferenceZero, Failed, EmptyInput)
  /// min_i v̂_i·ŵ over the non-zero rows for the returned ŵ (t* for Separated max-margin; 0 up to rounding for
  /// ZeroMarginOnly; negative for SoftMargin). NaN when there are no rows.
  double margin = std::numeric_limits<double>::quiet_NaN();
  /// The optimum of the objective's LP (t*, the mean margin, or m*) when it was optimal, NaN otherwise.
  double primaryObjective = std::numeric_limits<double>::quiet_NaN();
  LpStatus primaryLpStatus = LpStatus::Failed;  ///< outcome of the objective's LP (Failed also when none was solved)
  bool primaryFellBack = false;  ///< a reference objective's LP was not optimal and the max-margin chain took over

  std::size_t inputRows = 0;     ///< n
  std::size_t zeroRows = 0;      ///< rows dropped because ‖v‖₂ < kZeroRow
  std::size_t usedRows = 0;      ///< n − zeroRows
  /// Rows with v̂·ŵ < −violationTolerance·‖ŵ‖₁. 0 when ŵ = 0 (it meets every row trivially; the status says
  /// that it is not a fit).
  std::size_t violatedRows = 0;
  std::size_t equalityRows = 0;  ///< implicit equalities found in step 2 (ZeroMarginOnly, or before SoftMargin)
  std::size_t lpsSolved = 0;
  bool centred = false;  ///< ŵ is the centre of the max-margin optimal face (LearnerOptions::uniqueOptimum)
  int faceDimension = -1;  ///< dim of that face when it was found (0: a unique optimum), −1 otherwise
  std::optional<PosteriorSummary> posterior;  ///< set by a Bayesian learner
  std::optional<RobustSummary> robust{};      ///< set by the robust-EM learner
  /// ŵ ≠ 0 lies in the lineality space of the rows' cone: |v̂_i·ŵ| ≤ violationTolerance·‖ŵ‖₁ for every row, so ŵ
  /// says nothing the rows taught (any learner; the max-margin chain then reports NotIdentified).
  bool degenerate = false;

  /// True when ŵ satisfies every row and is not degenerate (Separated or ZeroMarginOnly).
  [[nodiscard]] bool consistent() const {
    return !degenerate && (status == LearnerStatus::Separated || status == LearnerStatus::ZeroMarginOnly);
  }
};

/// Learns ŵ from the rows of D (see the header comment). Throws std::invalid_argument when `rows` has no columns or
/// a non-finite entry, or the options are out of range.
[[nodiscard]] LearnerResult learnReward(const Matrix& rows, LpSolver& solver, const LearnerOptions& options = {});

struct LearnerEntry;
/// The three objectives in the learner registry (learning/LearnerRegistry.hpp): "max-margin", and the authors'
/// "reference-mean-margin" and "reference-maximin" (both see D's non-redundant rows, as the authors' code does; keys
/// epsilon and zero_on_failure).
[[nodiscard]] LearnerEntry maxMarginLearner();
[[nodiscard]] LearnerEntry referenceMeanMarginLearner();
[[nodiscard]] LearnerEntry referenceMaximinLearner();

}  // namespace hscot
