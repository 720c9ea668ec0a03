#pragma once
// The reward-ambiguity measure G(D) of the paper (§3): the fraction of the unit ball of reward space in which every
// constraint holds,
//
//   G(V) = vol({ w : ‖w‖₂ ≤ 1, V w ≥ 0 }) / vol(B^d)          (V: n × d, row i = v_i, any length),
//
// which for homogeneous rows is the normalised solid angle of the cone C(V) = { w : V w ≥ 0 }: the direction w/‖w‖
// of a uniform point of the ball is uniform on the sphere, so G = σ(C ∩ S^{d−1}) / σ(S^{d−1}). Zero rows
// (‖v‖₂ < tolerance::kZeroRow) constrain nothing and are ignored; no rows gives G = 1; a half-space 1/2; the
// orthant 2^−d.
//
// Exact in two and three dimensions:
//   d = 2  C ∩ S¹ is an intersection of half-circles [θ_i − π/2, θ_i + π/2] (θ_i = atan2 v_i): the boundary angles
//          cut the circle into intervals, each wholly feasible or not (tested at its midpoint); G = length / 2π.
//   d = 3  C ∩ S² is a convex spherical polygon. By Girard's theorem its area is Σ interior angles − (k − 2)π; the
//          interior angle between adjacent edges on the great circles of the unit rows a, b is π − ∠(a, b), so
//            area = 2π − Σ_{vertices} ∠(a_i, a_j)      (a_i, a_j the two facets meeting at the vertex),
//          which also covers the hemisphere (one facet, no vertex: 2π) and the lune (two facets, two vertices:
//          2π − 2∠). A row is a facet when its great circle meets C in an arc of positive length (a 2-D problem in
//          the plane a^⊥); the arc's end points are the vertices. G = area / 4π.
// An equality pair (a and −a) or an arc set of measure zero gives G = 0 with status Empty.
//
// Estimators for any d (used for d ≥ 4), seeded and with a 95% confidence interval:
//   Sampling    n directions u ~ N(0, I) (uniform on the sphere), p̂ = hits / n, Wilson score interval. Converged
//               when the interval's half-width is at most relativeTarget·p̂; a thin cone (few or no hits within
//               maxSamples) is Stuck, never a plausible-looking 0.
//   HitAndRun   multiphase Monte Carlo with an annealed sequence of nested convex bodies (the multiphase scheme of
//               Dyer, Frieze and Kannan's volume algorithms, sampled by hit-and-run). With c the cone's Chebyshev
//               direction (below),
//                 K(s) = { w : ‖w‖ ≤ 1, c·w ≥ 0, (v̂_i + s c)·w ≥ 0 ∀i },   K(∞) = half ball, K(0) = C ∩ B,
//               nested as s decreases; G = ½ · Π_k p_k with p_k = vol K(s_{k+1}) / vol K(s_k)
//                 = P(s_req(w) ≤ s_{k+1} | w uniform in K(s_k)),   s_req(w) = max_i (−v̂_i·w)/(c·w).
//               The levels s_{k+1} are medians of s_req over a pilot walk (its own stream) so that every p_k ≈ ½
//               however thin the cone: about log₂(1/2G) phases. Each p_k is estimated by `chains` independent
//               hit-and-run walks in K(s_k) from ½c. A step draws a uniform direction u and a uniform point of the
//               chord {x + λu} ∩ K, in closed form: the ball gives
//                 λ ∈ [−x·u − √((x·u)² − ‖x‖² + 1), −x·u + √(…)],
//               each half-space a·x + λ a·u ≥ 0 one more bound. The chains' means are independent, so
//               Var(log Ĝ) ≈ Σ_k s_k² / p̂_k² (s_k² the variance of the mean of chain means); the interval is
//               exp(log Ĝ ± t σ) with Student's t for chains − 1 degrees of freedom. Steps double (up to maxSteps per
//               walk) until the relative half-width is at most relativeTarget (Converged); otherwise, or when a phase
//               sees no hit, a walk cannot move, or the cone reaches behind c·w = 0 (a wide cone: use sampling),
//               Stuck.
//   Both first decide whether C has an interior: the LP max { t : v̂_i·w ≥ t, −1 ≤ w ≤ 1 } ≤ kConeInterior means
//   G = 0 (status Empty).
// Every random number comes from the Rng given (child streams by phase, chain and round), so the result depends on the
// seed only.
#include "hscot/core/Rng.hpp"
#include "hscot/core/Types.hpp"
#include "hscot/lp/LpSolver.hpp"

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace hscot {

enum class VolumeStatus {
  Converged,  ///< exact, or an estimate whose interval met the target
  Stuck,      ///< the estimator could not reach the target (thin cone for sampling, a walk that cannot move)
  Empty,      ///< the cone has an empty interior: G = 0
};

enum class VolumeMethod { ExactArcs, ExactGirard, Sampling, HitAndRun };

[[nodiscard]] std::string_view toString(VolumeStatus status);
[[nodiscard]] std::string_view toString(VolumeMethod method);

struct VolumeEstimate {
  double value = 0.0;  ///< G (exact or estimated)
  double lower = 0.0;  ///< 95% interval (equal to value for exact methods)
  double upper = 0.0;
  VolumeStatus status = VolumeStatus::Converged;
  VolumeMethod method = VolumeMethod::ExactArcs;
  std::int64_t samples = 0;  ///< directions drawn (Sampling) or walk steps taken (HitAndRun)
  int phases = 0;            ///< annealing phases (HitAndRun)
  std::string note;          ///< why it is Stuck or Empty
  [[nodiscard]] bool exact() const { return method == VolumeMethod::ExactArcs || method == VolumeMethod::ExactGirard; }
  [[nodiscard]] bool contains(double g) const { return lower <= g && g <= upper; }
};

/// The feasible arcs of C ∩ S¹ for d = 2: disjoint [start, end] angles with start ∈ [0, 2π), end > start, in
/// ascending order of start (an arc may wrap past 2π). No rows → one arc [0, 2π].
[[nodiscard]] std::vector<std::pair<double, double>> feasibleArcs2d(const Matrix& V);

/// Exact G for d = 2 (arcs).
[[nodiscard]] VolumeEstimate coneVolume2d(const Matrix& V);
/// Exact G for d = 3 (Girard's theorem).
[[nodiscard]] VolumeEstimate coneVolume3d(const Matrix& V);

struct SamplingVolumeOptions {
  std::int64_t batch = 20'000;        ///< directions per round (the target is checked after each)
  std::int64_t maxSamples = 2'000'000;
  double relativeTarget = 0.02;  ///< half-width of the interval relative to the estimate
  double zScore = 1.959963984540054;  ///< normal quantile of the interval (1.96: 95%; 3.29: 99.9%)
};
[[nodiscard]] VolumeEstimate samplingConeVolume(const Matrix& V, LpSolver& solver, Rng& rng,
                                                const SamplingVolumeOptions& options = {});

struct HitAndRunVolumeOptions {
  int chains = 16;                ///< independent walks per phase
  int burnIn = 100;               ///< steps discarded at the start of each walk (multiplied by d)
  int initialSteps = 1'000;       ///< counted steps per walk in the first round; doubled every round
  int maxSteps = 16'000;          ///< counted steps per walk at most
  double relativeTarget = 0.05;   ///< relative half-width of the 95% interval
  int maxPhases = 200;            ///< annealing phases at most
  double zScore = 1.959963984540054;  ///< the interval's level as a normal quantile (Student's t is scaled by it/1.96)
};
[[nodiscard]] VolumeEstimate hitAndRunConeVolume(const Matrix& V, LpSolver& solver, Rng& rng,
                                                 const HitAndRunVolumeOptions& options = {});

struct ConeVolumeOptions {
  SamplingVolumeOptions sampling{20'000, 200'000, 0.02, 1.959963984540054};
  HitAndRunVolumeOptions hitAndRun;
};
/// Exact for d = 2 and 3; otherwise sampling, and hit-and-run when sampling is Stuck (a thin cone).
[[nodiscard]] VolumeEstimate coneVolume(const Matrix& V, LpSolver& solver, Rng& rng,
                                        const ConeVolumeOptions& options = {});

/// `count` points of C ∩ B (the rows' cone within the unit ball), close to uniform: one hit-and-run walk (the
/// step above) from half the cone's unit Chebyshev direction (from 0 when there are no rows), `thinning` steps between
/// kept points after d·thinning steps of burn-in. Their directions are close to uniform on C ∩ S^{d−1}, so the share of
/// points in a sub-cone estimates its share of G. Empty when C has no interior. Throws for count < 0 or thinning < 1.
[[nodiscard]] std::vector<Vector> coneSamples(const Matrix& V, int dimension, LpSolver& solver, Rng& rng, int count,
                                              int thinning = 10);

struct ChebyshevPoint {
  double margin = 0.0;  ///< max { t : v̂_i·w ≥ t, −1 ≤ w ≤ 1 } (≤ kConeInterior: empty interior)
  Vector point;         ///< the maximiser w (d entries); empty when the LP failed
  bool solved = false;
};
/// The cone's deepest point in the box (see above).
[[nodiscard]] ChebyshevPoint coneChebyshevPoint(const Matrix& V, LpSolver& solver);

}  // namespace hscot
