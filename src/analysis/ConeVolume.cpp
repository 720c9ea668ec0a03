#include "hscot/analysis/ConeVolume.hpp"

#include "hscot/constraints/ConeGeometry.hpp"
#include "hscot/core/Error.hpp"
#include "hscot/core/Tolerances.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace hscot {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kZ95 = 1.959963984540054;  // the 97.5% quantile of N(0, 1)

void requireFinite(const Matrix& V, std::string_view what) {
  if (V.cols() == 0) throwInvalid("{}: the rows have no columns (d = 0)", what);
  if (!V.allFinite()) throwInvalid("{}: the rows have a non-finite entry", what);
}

bool hasEqualityPair(const Matrix& U) {
  for (Eigen::Index i = 0; i < U.rows(); ++i)
    for (Eigen::Index j = i + 1; j < U.rows(); ++j)
      if (U.row(i).dot(U.row(j)) <= -1.0 + tolerance::kAntiparallelRows) return true;
  return false;
}

double wrapAngle(double a) {
  double r = std::fmod(a, kTwoPi);
  if (r < 0.0) r += kTwoPi;
  return r;
}

VolumeEstimate exactEstimate(double g, VolumeMethod method) {
  VolumeEstimate e;
  e.method = method;
  e.value = e.lower = e.upper = g;
  return e;
}

VolumeEstimate emptyEstimate(VolumeMethod method, std::string note) {
  VolumeEstimate e = exactEstimate(0.0, method);
  e.status = VolumeStatus::Empty;
  e.note = std::move(note);
  return e;
}

/// Wilson score interval for k hits in n draws (normal quantile z).
std::pair<double, double> wilson(std::int64_t k, std::int64_t n, double z) {
  const double nn = static_cast<double>(n);
  const double p = static_cast<double>(k) / nn;
  const double z2 = z * z;
  const double centre = (p + z2 / (2.0 * nn)) / (1.0 + z2 / nn);
  const double half = z / (1.0 + z2 / nn) * std::sqrt(p * (1.0 - p) / nn + z2 / (4.0 * nn * nn));
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

Vector randomDirection(Eigen::Index d, Rng& rng) {
  Vector u(d);
  for (;;) {
    for (Eigen::Index j = 0; j < d; ++j) u(j) = rng.normal();
    const double n = u.norm();
    if (n > 0.0) return u / n;
  }
}

}  // namespace

std::string_view toString(VolumeStatus status) {
  switch (status) {
    case VolumeStatus::Converged: return "converged";
    case VolumeStatus::Stuck: return "stuck";
    case VolumeStatus::Empty: return "empty";
  }
  return "unknown";
}

std::string_view toString(VolumeMethod method) {
  switch (method) {
    case VolumeMethod::ExactArcs: return "exact-arcs";
    case VolumeMethod::ExactGirard: return "exact-girard";
    case VolumeMethod::Sampling: return "sampling";
    case VolumeMethod::HitAndRun: return "hit-and-run";
  }
  return "unknown";
}

std::vector<std::pair<double, double>> feasibleArcs2d(const Matrix& V) {
  requireFinite(V, "feasibleArcs2d");
  if (V.cols() != 2) throwInvalid("feasibleArcs2d: rows have {} columns, expected 2", V.cols());
  const Matrix U = unitRows(V).rows;
  if (U.rows() == 0) return {{0.0, kTwoPi}};
  // Row v = (cos θ, sin θ) holds on the half-circle [θ − π/2, θ + π/2]; its two end points are boundaries.
  std::vector<double> cuts;
  for (Eigen::Index i = 0; i < U.rows(); ++i) {
    const double theta = std::atan2(U(i, 1), U(i, 0));
    cuts.push_back(wrapAngle(theta - std::numbers::pi / 2));
    cuts.push_back(wrapAngle(theta + std::numbers::pi / 2));
  }
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  // Between consecutive boundaries every row keeps its sign, so the midpoint decides the whole interval.
  std::vector<std::pair<double, double>> pieces;
  for (std::size_t k = 0; k < cuts.size(); ++k) {
    const double a = cuts[k];
    const double b = k + 1 < cuts.size() ? cuts[k + 1] : cuts[0] + kTwoPi;
    if (!(b > a)) continue;
    const double mid = 0.5 * (a + b);
    const Vector u{{std::cos(mid), std::sin(mid)}};
    if ((U * u).minCoeff() >= 0.0) pieces.emplace_back(a, b);
  }
  // Merge touching pieces, including the one that wraps past 2π.
  std::vector<std::pair<double, double>> arcs;
  for (const auto& piece : pieces) {
    if (!arcs.empty() && arcs.back().second == piece.first) arcs.back().second = piece.second;
    else arcs.push_back(piece);
  }
  if (arcs.size() > 1 && arcs.back().second == arcs.front().first + kTwoPi) {
    arcs.front().first = arcs.back().first;
    arcs.front().second += kTwoPi;
    arcs.pop_back();
    std::sort(arcs.begin(), arcs.end());
  }
  return arcs;
}

VolumeEstimate coneVolume2d(const Matrix& V) {
  const auto arcs = feasibleArcs2d(V);
  double length = 0.0;
  for (const auto& [a, b] : arcs) length += b - a;
  if (length < tolerance::kVolumeArc) return emptyEstimate(VolumeMethod::ExactArcs, "the feasible arc has length 0");
  return exactEstimate(std::min(1.0, length / kTwoPi), VolumeMethod::ExactArcs);
}

VolumeEstimate coneVolume3d(const Matrix& V) {
  requireFinite(V, "coneVolume3d");
  if (V.cols() != 3) throwInvalid("coneVolume3d: rows have {} columns, expected 3", V.cols());
  const Matrix all = unitRows(V).rows;
  if (all.rows() == 0) return exactEstimate(1.0, VolumeMethod::ExactGirard);
  if (hasEqualityPair(all)) return emptyEstimate(VolumeMethod::ExactGirard, "an equality pair (v and -v)");
  // Drop repeated directions (first kept), so that every remaining row has a well-defined great circle.
  std::vector<Eigen::Index> distinct;
  for (Eigen::Index i = 0; i < all.rows(); ++i) {
    bool repeated = false;
    for (const Eigen::Index j : distinct)
      if (all.row(i).dot(all.row(j)) >= 1.0 - tolerance::kAntiparallelRows) repeated = true;
    if (!repeated) distinct.push_back(i);
  }
  const auto n = static_cast<Eigen::Index>(distinct.size());
  Matrix U(n, 3);
  for (Eigen::Index k = 0; k < n; ++k) U.row(k) = all.row(distinct[static_cast<std::size_t>(k)]);

  // Facet test: the arc of C on the great circle a_i^⊥, parametrised p(t) = cos t e1 + sin t e2.
  struct Facet {
    Eigen::Index row;
    Vector e1, e2;
    std::vector<std::pair<double, double>> arcs;
  };
  std::vector<Facet> facets;
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Vector3d a = U.row(i).transpose();
    const Eigen::Vector3d helper =
        std::abs(a(0)) < 0.9 ? Eigen::Vector3d(1.0, 0.0, 0.0) : Eigen::Vector3d(0.0, 1.0, 0.0);
    const Eigen::Vector3d e1 = a.cross(helper).normalized();
    const Eigen::Vector3d e2 = a.cross(e1);
    Matrix P(n - 1, 2);
    Eigen::Index r = 0;
    for (Eigen::Index j = 0; j < n; ++j) {
      if (j == i) continue;
      P(r, 0) = U.row(j).dot(e1.transpose());
      P(r, 1) = U.row(j).dot(e2.transpose());
      ++r;
    }
    auto arcs = feasibleArcs2d(P);
    double length = 0.0;
    for (const auto& [s, e] : arcs) length += e - s;
    if (length >= tolerance::kVolumeArc) facets.push_back({i, Vector(e1), Vector(e2), std::move(arcs)});
  }
  if (facets.empty()) return emptyEstimate(VolumeMethod::ExactGirard, "no row meets the cone in an arc");

  // Girard: area = 2π − Σ over vertices of ∠(a_i, a_j); each vertex is the end of two facets' arcs, so each facet
  // contributes half the angle at each of its arc's two ends. The neighbour at an end point p is the other facet whose
  // great circle passes closest to p.
  double exterior = 0.0;
  for (const Facet& f : facets) {
    for (const auto& [s, e] : f.arcs) {
      if (e - s >= kTwoPi - tolerance::kVolumeArc) continue;  // a whole great circle: a hemisphere, no vertex
      for (const double t : {s, e}) {
        const Vector p = std::cos(t) * f.e1 + std::sin(t) * f.e2;
        double best = std::numeric_limits<double>::infinity();
        Eigen::Index neighbour = -1;
        for (const Facet& g : facets) {
          if (g.row == f.row) continue;
          const double off = std::abs(U.row(g.row).dot(p));
          if (off < best) {
            best = off;
            neighbour = g.row;
          }
        }
        if (neighbour < 0) continue;
        const double c = std::clamp(U.row(f.row).dot(U.row(neighbour)), -1.0, 1.0);
        exterior += 0.5 * std::acos(c);
      }
    }
  }
  const double area = kTwoPi - exterior;
  if (area < tolerance::kVolumeArc) return emptyEstimate(VolumeMethod::ExactGirard, "the spherical polygon has area 0");
  return exactEstimate(std::min(1.0, area / (2.0 * kTwoPi)), VolumeMethod::ExactGirard);
}

ChebyshevPoint coneChebyshevPoint(const Matrix& V, LpSolver& solver) {
  requireFinite(V, "coneChebyshevPoint");
  const Matrix U = unitRows(V).rows;
  const Eigen::Index d = V.cols();
  // Variables (w_1..w_d, t): maximise t subject to v̂_i·w − t ≥ 0, −1 ≤ w ≤ 1, 0 ≤ t ≤ 1 (w = 0, t = 0 is feasible).
  LpProblem lp = LpProblem::withVariables(d + 1, -1.0, 1.0);
  lp.sense = LpSense::Maximise;
  lp.objective(d) = 1.0;
  lp.columnLower(d) = 0.0;
  for (Eigen::Index i = 0; i < U.rows(); ++i) {
    Vector row(d + 1);
    row.head(d) = U.row(i).transpose();
    row(d) = -1.0;
    lp.addRow(row, 0.0, kLpInfinity);
  }
  ChebyshevPoint result;
  if (U.rows() == 0) {
    result.margin = 1.0;
    result.point = Vector::Zero(d);
    result.point(0) = 1.0;
    result.solved = true;
    return result;
  }
  const LpResult solved = solver.solve(lp);
  if (solved.status != LpStatus::Optimal) return result;
  result.solved = true;
  result.margin = solved.objective;
  result.point = solved.x.head(d);
  return result;
}

VolumeEstimate samplingConeVolume(const Matrix& V, LpSolver& solver, Rng& rng, const SamplingVolumeOptions& options) {
  requireFinite(V, "samplingConeVolume");
  if (options.batch < 1 || options.maxSamples < options.batch || !(options.relativeTarget > 0.0) ||
      !(options.zScore > 0.0))
    throwInvalid("samplingConeVolume: need batch ≥ 1, maxSamples ≥ batch and relativeTarget > 0 (got {}, {}, {})",
                 options.batch, options.maxSamples, options.relativeTarget);
  const ChebyshevPoint centre = coneChebyshevPoint(V, solver);
  if (centre.solved && centre.margin <= tolerance::kConeInterior)
    return emptyEstimate(VolumeMethod::Sampling, "the cone has an empty interior (Chebyshev margin 0)");
  const Matrix U = unitRows(V).rows;
  VolumeEstimate e;
  e.method = VolumeMethod::Sampling;
  std::int64_t hits = 0;
  std::int64_t n = 0;
  for (std::uint64_t round = 0; n < options.maxSamples; ++round) {
    Rng stream = rng.child("sampling-round", {round});
    for (std::int64_t k = 0; k < options.batch; ++k) {
      const Vector u = randomDirection(V.cols(), stream);
      if (U.rows() == 0 || (U * u).minCoeff() >= 0.0) ++hits;
    }
    n += options.batch;
    const auto [lo, hi] = wilson(hits, n, options.zScore);
    e.value = static_cast<double>(hits) / static_cast<double>(n);
    e.lower = lo;
    e.upper = hi;
    e.samples = n;
    if (hits > 0 && 0.5 * (hi - lo) <= options.relativeTarget * e.value) {
      e.status = VolumeStatus::Converged;
      return e;
    }
  }
  e.status = VolumeStatus::Stuck;
  e.note = fmt::format("{} hits in {} directions: too thin for sampling", hits, n);
  return e;
}

namespace {

/// Student-t 97.5% quantiles for 1..30 degrees of freedom (the chains' means are few).
double tQuantile(int dof) {
  static const double table[30] = {12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
                                   2.201,  2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086,
                                   2.080,  2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042};
  return dof >= 1 && dof <= 30 ? table[dof - 1] : kZ95;
}

/// One hit-and-run walk in K = { ‖x‖ ≤ 1, A x ≥ 0 } from `start`; calls visit(x) after every counted step. Returns
/// the number of steps whose chord was too short to move.
template <typename Visit>
int walk(const Matrix& A, const Vector& start, int burnIn, int steps, Rng& rng, Visit&& visit) {
  Vector x = start;
  int frozen = 0;
  const Eigen::Index d = x.size();
  for (int step = 0; step < burnIn + steps; ++step) {
    const Vector u = randomDirection(d, rng);
    const double xu = x.dot(u);
    const double root = std::sqrt(std::max(0.0, xu * xu - x.squaredNorm() + 1.0));
    double lo = -xu - root;  // the ball: ‖x + λu‖ ≤ 1
    double hi = -xu + root;
    const Vector ax = A * x;
    const Vector au = A * u;
    for (Eigen::Index k = 0; k < A.rows(); ++k) {  // a_k·x + λ a_k·u ≥ 0
      if (au(k) > 0.0) lo = std::max(lo, -ax(k) / au(k));
      else if (au(k) < 0.0) hi = std::min(hi, -ax(k) / au(k));
    }
    if (hi - lo >= tolerance::kHitAndRunChord) x += (lo + (hi - lo) * rng.uniform()) * u;
    else ++frozen;
    if (step >= burnIn) visit(x);
  }
  return frozen;
}

}  // namespace

VolumeEstimate hitAndRunConeVolume(const Matrix& V, LpSolver& solver, Rng& rng, const HitAndRunVolumeOptions& options) {
  requireFinite(V, "hitAndRunConeVolume");
  if (options.chains < 2 || options.burnIn < 0 || options.initialSteps < 1 || options.maxSteps < options.initialSteps ||
      !(options.relativeTarget > 0.0) || options.maxPhases < 1 || !(options.zScore > 0.0))
    throwInvalid("hitAndRunConeVolume: need chains ≥ 2, burnIn ≥ 0, 1 ≤ initialSteps ≤ maxSteps, relativeTarget > 0, "
                 "maxPhases ≥ 1");
  const Eigen::Index d = V.cols();
  VolumeEstimate e;
  e.method = VolumeMethod::HitAndRun;
  const ChebyshevPoint centre = coneChebyshevPoint(V, solver);
  if (!centre.solved) {
    e.status = VolumeStatus::Stuck;
    e.note = "the interior-point LP failed";
    return e;
  }
  if (centre.margin <= tolerance::kConeInterior)
    return emptyEstimate(VolumeMethod::HitAndRun, "the cone has an empty interior (Chebyshev margin 0)");
  const Matrix U = unitRows(V).rows;
  if (U.rows() == 0) {
    e.value = e.lower = e.upper = 1.0;
    return e;
  }
  // The direction c: the normalised sum of the rows when it is inside C, else the Chebyshev point. The part of C
  // behind the hyperplane c·w = 0 must be empty (true for every cone that fits in an open half-space around c).
  std::vector<Vector> candidates;
  const Vector sum = U.colwise().sum().transpose();
  if (sum.norm() > 0.0 && (U * sum).minCoeff() > 0.0) candidates.push_back(sum / sum.norm());
  candidates.push_back(centre.point / centre.point.norm());
  Vector c;
  for (const Vector& candidate : candidates) {
    Matrix behind(U.rows() + 1, d);
    behind << U, -candidate.transpose();
    const ChebyshevPoint back = coneChebyshevPoint(behind, solver);
    if (back.solved && back.margin <= tolerance::kConeInterior) {
      c = candidate;
      break;
    }
  }
  if (c.size() == 0) {
    e.status = VolumeStatus::Stuck;
    e.note = "the cone reaches behind its centre's hyperplane (it is not thin: use sampling)";
    e.value = e.lower = e.upper = std::numeric_limits<double>::quiet_NaN();
    return e;
  }
  // K(s) = { ‖w‖ ≤ 1, c·w ≥ 0, (v̂_i + s c)·w ≥ 0 ∀i }: K(∞) is the half ball, K(0) = C ∩ B, nested as s decreases.
  // A point w of K(s) lies in K(s′) iff s′ ≥ s_req(w) = max_i (−v̂_i·w) / (c·w).
  const auto rowsAt = [&](double s) {
    if (std::isinf(s)) return Matrix(c.transpose());
    Matrix A(U.rows() + 1, d);
    A.row(0) = c.transpose();
    for (Eigen::Index i = 0; i < U.rows(); ++i) A.row(i + 1) = U.row(i) + s * c.transpose();
    return A;
  };
  const auto required = [&](const Vector& w) {
    const double cw = c.dot(w);
    if (!(cw > 0.0)) return std::numeric_limits<double>::infinity();
    return (-(U * w)).maxCoeff() / cw;
  };
  const Vector start = 0.5 * c;
  const int burnIn = options.burnIn * static_cast<int>(d);
  // The schedule s_0 = ∞ > s_1 > … > s_m = 0, each s_{k+1} the median of s_req over a pilot walk in K(s_k) (its own
  // stream, so that choosing the schedule does not bias the ratios estimated afterwards); once a quarter of the pilot
  // points already lie in C, the next level is 0.
  std::vector<double> schedule{std::numeric_limits<double>::infinity()};
  while (schedule.back() > 0.0) {
    if (static_cast<int>(schedule.size()) > options.maxPhases) {
      e.status = VolumeStatus::Stuck;
      e.note = fmt::format("more than {} annealing phases", options.maxPhases);
      e.value = e.lower = e.upper = std::numeric_limits<double>::quiet_NaN();
      return e;
    }
    Rng pilot = rng.child("pilot", {schedule.size()});
    std::vector<double> req;
    (void)walk(rowsAt(schedule.back()), start, burnIn, options.initialSteps, pilot,
               [&](const Vector& x) { req.push_back(required(x)); });
    std::sort(req.begin(), req.end());
    const double quarter = req[req.size() / 4];
    const double median = req[req.size() / 2];
    const double next = quarter <= 0.0 ? 0.0 : std::max(0.0, std::min(median, 0.5 * schedule.back()));
    schedule.push_back(std::isinf(schedule.back()) ? std::max(0.0, median) : next);
  }
  e.phases = static_cast<int>(schedule.size()) - 1;
  for (int steps = options.initialSteps, round = 0;; steps *= 2, ++round) {
    double logG = std::log(0.5);  // vol(half ball) / vol(B)
    double varLog = 0.0;
    for (std::size_t k = 0; k + 1 < schedule.size(); ++k) {
      const Matrix A = rowsAt(schedule[k]);
      const double target = schedule[k + 1];
      std::vector<double> means(static_cast<std::size_t>(options.chains), 0.0);
      for (int chain = 0; chain < options.chains; ++chain) {
        Rng stream = rng.child("hit-and-run", {static_cast<std::uint64_t>(round), k, static_cast<std::uint64_t>(chain)});
        std::int64_t hits = 0;
        const int frozen = walk(A, start, burnIn, steps, stream, [&](const Vector& x) {
          if (required(x) <= target) ++hits;
        });
        e.samples += burnIn + steps;
        if (frozen * 2 > burnIn + steps) {
          e.status = VolumeStatus::Stuck;
          e.note = fmt::format("phase {}: a walk could not move in {} of {} steps", k + 1, frozen, burnIn + steps);
          e.value = e.lower = e.upper = std::numeric_limits<double>::quiet_NaN();
          return e;
        }
        means[static_cast<std::size_t>(chain)] = static_cast<double>(hits) / steps;
      }
      double p = 0.0;
      for (const double m : means) p += m;
      p /= options.chains;
      double s2 = 0.0;
      for (const double m : means) s2 += (m - p) * (m - p);
      s2 /= static_cast<double>(options.chains - 1) * options.chains;
      if (p <= 0.0) {
        e.status = VolumeStatus::Stuck;
        e.note = fmt::format("phase {}: no walk point reached the next level", k + 1);
        e.value = e.lower = e.upper = std::numeric_limits<double>::quiet_NaN();
        return e;
      }
      logG += std::log(p);
      varLog += s2 / (p * p);
    }
    const double z = tQuantile(options.chains - 1) * options.zScore / kZ95;
    const double sigma = std::sqrt(varLog);
    e.value = std::exp(logG);
    e.lower = std::exp(logG - z * sigma);
    e.upper = std::min(1.0, std::exp(logG + z * sigma));
    const double relHalf = 0.5 * (e.upper - e.lower) / e.value;
    if (relHalf <= options.relativeTarget) {
      e.status = VolumeStatus::Converged;
      return e;
    }
    if (steps * 2 > options.maxSteps) {
      e.status = VolumeStatus::Stuck;
      e.note = fmt::format("relative half-width {:.3g} above the target {:.3g} after {} steps per walk", relHalf,
                           options.relativeTarget, steps);
      return e;
    }
  }
}

VolumeEstimate coneVolume(const Matrix& V, LpSolver& solver, Rng& rng, const ConeVolumeOptions& options) {
  requireFinite(V, "coneVolume");
  if (V.cols() == 2) return coneVolume2d(V);
  if (V.cols() == 3) return coneVolume3d(V);
  Rng samplingStream = rng.child("sampling");
  VolumeEstimate sampled = samplingConeVolume(V, solver, samplingStream, options.sampling);
  if (sampled.status != VolumeStatus::Stuck) return sampled;
  Rng walkStream = rng.child("walk");
  return hitAndRunConeVolume(V, solver, walkStream, options.hitAndRun);
}

std::vector<Vector> coneSamples(const Matrix& V, int dimension, LpSolver& solver, Rng& rng, int count,
                                int thinning) {
  if (count < 0 || thinning < 1) throwInvalid("coneSamples: need count ≥ 0 and thinning ≥ 1");
  requireFinite(V, "coneSamples");
  if (V.rows() > 0 && V.cols() != dimension) throwInvalid("coneSamples: rows of {} entries, d = {}", V.cols(), dimension);
  std::vector<Eigen::Index> kept;
  for (Eigen::Index i = 0; i < V.rows(); ++i)
    if (V.row(i).norm() >= tolerance::kZeroRow) kept.push_back(i);
  Matrix A(static_cast<Eigen::Index>(kept.size()), dimension);
  for (std::size_t i = 0; i < kept.size(); ++i)
    A.row(static_cast<Eigen::Index>(i)) = V.row(kept[i]) / V.row(kept[i]).norm();
  Vector start = Vector::Zero(dimension);
  if (A.rows() > 0) {
    const ChebyshevPoint centre = coneChebyshevPoint(A, solver);
    if (!centre.solved || centre.margin <= tolerance::kConeInterior || centre.point.norm() == 0.0) return {};
    start = 0.5 * centre.point / centre.point.norm();
  }
  std::vector<Vector> samples;
  samples.reserve(static_cast<std::size_t>(count));
  int step = 0;
  walk(A, start, dimension * thinning, count * thinning, rng, [&](const Vector& x) {
    if (++step % thinning == 0) samples.push_back(x);
  });
  return samples;
}

}  // namespace hscot
