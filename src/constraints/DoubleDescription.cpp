#include "hscot/constraints/DoubleDescription.hpp"

#include "hscot/core/Tolerances.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <iterator>
#include <limits>
#include <span>

namespace hscot {
namespace {

using DdIndex = Eigen::Index;
constexpr double kDdInfinity = std::numeric_limits<double>::infinity();

/// w scaled to ‖w‖∞ = 1, checked: u·w ≤ −kRayWitnessMargin·‖u‖ and every row of D and A ≥ −kRayWitnessSlack.
bool checkedDdWitness(Vector& w, const Vector& u, const Matrix& D, const Matrix& A) {
  const double scale = w.lpNorm<Eigen::Infinity>();
  if (!(scale > 0.0) || !w.allFinite()) return false;
  w /= scale;
  if (!(u.dot(w) <= -kRayWitnessMargin * u.norm())) return false;
  for (DdIndex i = 0; i < D.rows(); ++i)
    if (D.row(i).dot(w) < -kRayWitnessSlack) return false;
  for (DdIndex i = 0; i < A.rows(); ++i)
    if (A.row(i).dot(w) < -kRayWitnessSlack) return false;
  return true;
}

/// −P_L u (the lineality direction that u sees most), with u·(−P_L u) = −‖P_L u‖²; `uLineality` = L u.
Vector negatedLinealityPart(const Matrix& L, const Vector& uLineality) { return -(L.transpose() * uLineality); }

}  // namespace

DoubleDescription::DoubleDescription(Eigen::Index d, std::size_t maxRays)
    : d_(d), maxRays_(maxRays), lineality_(Matrix::Identity(d, d)), rays_(0, d) {}

void DoubleDescription::growBits() {
  const std::size_t needed = rowCount_ / 64 + 1;
  if (needed <= words_) return;
  std::vector<std::uint64_t> grown(rayCount() * needed, 0);
  for (std::size_t r = 0; r < rayCount(); ++r)
    std::copy_n(tight_.begin() + static_cast<std::ptrdiff_t>(r * words_), words_,
                grown.begin() + static_cast<std::ptrdiff_t>(r * needed));
  tight_ = std::move(grown);
  words_ = needed;
}

void DoubleDescription::addRow(const Eigen::Ref<const Vector>& a) {
  ++rowCount_;
  if (!active_) return;
  growBits();
  const Vector row = a;
  const Vector inL = lineality_ * row;
  const double norm = inL.norm();
  if (lineality_.rows() > 0 && norm > tolerance::kRank) {
    addToLineality(row, inL, norm);
  } else {
    addToRays(row);
  }
  if (rayCount() > maxRays_) {
    active_ = false;
    rays_.resize(0, d_);
    tight_.clear();
  }
}

// Case (L) of the header: l₀ = P_L a/‖P_L a‖ leaves the lineality space and becomes a ray; the old rays move onto a's
// hyperplane along l₀.
void DoubleDescription::addToLineality(const Vector& a, const Vector& inL, double norm) {
  const std::size_t p = rowCount_ - 1;
  const Vector l0 = lineality_.transpose() * inL / norm;
  // L' = span(L) ∩ l₀^⊥: drop the basis row most aligned with l₀ (|L_i·l₀| = |(L a)_i|/norm, the largest is at least
  // 1/√k), project the others off l₀ and orthonormalise them (twice, for orthogonality to working precision).
  DdIndex drop = 0;
  inL.cwiseAbs().maxCoeff(&drop);
  Matrix next(lineality_.rows() - 1, d_);
  DdIndex kept = 0;
  for (DdIndex i = 0; i < lineality_.rows(); ++i) {
    if (i == drop) continue;
    Vector v = lineality_.row(i).transpose();
    for (int pass = 0; pass < 2; ++pass) {
      v -= l0.dot(v) * l0;
      for (DdIndex b = 0; b < kept; ++b) v -= next.row(b).dot(v) * next.row(b).transpose();
    }
    const double length = v.norm();
    if (!(length > tolerance::kRank)) continue;  // cannot happen in exact arithmetic
    next.row(kept++) = (v / length).transpose();
  }
  next.conservativeResize(kept, d_);
  lineality_ = std::move(next);

  const Vector along = rays_ * a;
  for (DdIndex r = 0; r < rays_.rows(); ++r) {
    Vector moved = rays_.row(r).transpose() - (along(r) / norm) * l0;
    const double length = moved.norm();
    rays_.row(r) = (length > 0.0 ? Vector(moved / length) : moved).transpose();
    tight_[static_cast<std::size_t>(r) * words_ + p / 64] |= std::uint64_t{1} << (p % 64);
  }
  rays_.conservativeResize(rays_.rows() + 1, d_);
  rays_.row(rays_.rows() - 1) = l0.transpose();
  tight_.resize(tight_.size() + words_, 0);
  std::uint64_t* bits = tight_.data() + (rayCount() - 1) * words_;
  for (std::size_t q = 0; q < p; ++q) bits[q / 64] |= std::uint64_t{1} << (q % 64);
}

// Case (R) of the header: one double-description step with the combinatorial adjacency test, on incidence lists
// (the rows tight on each ray, the rays tight on each row), so a step costs about Σ_rays |Z(ray)| per − ray.
void DoubleDescription::addToRays(const Vector& a) {
  const std::size_t p = rowCount_ - 1;
  const std::size_t rays = rayCount();
  const Vector value = rays_ * a;
  std::vector<signed char> sign(rays);
  bool anyMinus = false;
  for (std::size_t r = 0; r < rays; ++r) {
    const double x = value(static_cast<DdIndex>(r));
    sign[r] = x > tolerance::kExtremeRayZero ? 1 : x < -tolerance::kExtremeRayZero ? -1 : 0;
    anyMinus = anyMinus || sign[r] < 0;
  }
  const auto bitsOf = [&](std::size_t r) { return tight_.data() + r * words_; };
  Matrix nextRays(0, d_);
  std::vector<std::uint64_t> nextTight;
  if (anyMinus) {
    std::vector<std::size_t> rayStart(rays + 1, 0), rowStart(p + 1, 0), fill;
    std::vector<std::uint32_t> tightRows, incidence;
    for (std::size_t r = 0; r < rays; ++r) {
      for (std::size_t w = 0; w < words_; ++w) {
        for (std::uint64_t bits = bitsOf(r)[w]; bits != 0; bits &= bits - 1) {
          const auto q = static_cast<std::uint32_t>(w * 64 + static_cast<std::size_t>(std::countr_zero(bits)));
          tightRows.push_back(q);
          ++rowStart[q + 1];
        }
      }
      rayStart[r + 1] = tightRows.size();
    }
    for (std::size_t q = 0; q < p; ++q) rowStart[q + 1] += rowStart[q];
    incidence.resize(tightRows.size());
    fill.assign(rowStart.begin(), rowStart.end() - 1);
    for (std::size_t r = 0; r < rays; ++r)
      for (std::size_t k = rayStart[r]; k < rayStart[r + 1]; ++k)
        incidence[fill[tightRows[k]]++] = static_cast<std::uint32_t>(r);
    const auto rowsOf = [&](std::size_t r) {
      return std::span<const std::uint32_t>(tightRows.data() + rayStart[r], rayStart[r + 1] - rayStart[r]);
    };
    const auto raysOf = [&](std::size_t q) {
      return std::span<const std::uint32_t>(incidence.data() + rowStart[q], rowStart[q + 1] - rowStart[q]);
    };

    const DdIndex pointed = d_ - lineality_.rows();
    const auto minCommon = static_cast<std::size_t>(std::max<DdIndex>(pointed - 2, 0));
    std::vector<std::uint32_t> shared(rays, 0), touched, common, survivors, scratch;
    std::vector<Vector> created;
    std::vector<std::vector<std::uint32_t>> createdTight;
    for (std::size_t nr = 0; nr < rays; ++nr) {
      if (sign[nr] >= 0) continue;
      touched.clear();
      for (const std::uint32_t q : rowsOf(nr))
        for (const std::uint32_t r : raysOf(q))
          if (sign[r] > 0 && shared[r]++ == 0) touched.push_back(r);
      if (minCommon == 0)
        for (std::size_t r = 0; r < rays; ++r)
          if (sign[r] > 0 && shared[r] == 0) touched.push_back(static_cast<std::uint32_t>(r));
      for (const std::uint32_t pr : touched) {
        if (shared[pr] < minCommon) continue;
        common.clear();
        const auto a1 = rowsOf(pr), a2 = rowsOf(nr);
        std::set_intersection(a1.begin(), a1.end(), a2.begin(), a2.end(), std::back_inserter(common));
        bool adjacent = true;
        if (!common.empty()) {
          const auto first = raysOf(common.front());
          survivors.assign(first.begin(), first.end());
          for (std::size_t k = 1; k < common.size() && survivors.size() > 2; ++k) {
            scratch.clear();
            const auto next = raysOf(common[k]);
            std::set_intersection(survivors.begin(), survivors.end(), next.begin(), next.end(),
                                  std::back_inserter(scratch));
            survivors.swap(scratch);
          }
          adjacent = survivors.size() == 2;
        } else {
          adjacent = rays == 2;
        }
        if (!adjacent) continue;
        Vector direction = value(static_cast<DdIndex>(pr)) * rays_.row(static_cast<DdIndex>(nr)).transpose() -
                           value(static_cast<DdIndex>(nr)) * rays_.row(static_cast<DdIndex>(pr)).transpose();
        const double length = direction.norm();
        if (!(length > 0.0)) continue;
        created.push_back(direction / length);
        createdTight.push_back(common);
      }
      for (const std::uint32_t r : touched) shared[r] = 0;
    }
    std::size_t survivorsCount = 0;
    for (std::size_t r = 0; r < rays; ++r) survivorsCount += sign[r] >= 0 ? 1 : 0;
    nextRays.resize(static_cast<DdIndex>(survivorsCount + created.size()), d_);
    nextTight.assign((survivorsCount + created.size()) * words_, 0);
    DdIndex at = 0;
    for (std::size_t r = 0; r < rays; ++r) {
      if (sign[r] < 0) continue;
      nextRays.row(at) = rays_.row(static_cast<DdIndex>(r));
      std::copy_n(bitsOf(r), words_, nextTight.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(at) * words_));
      ++at;
    }
    for (std::size_t c = 0; c < created.size(); ++c, ++at) {
      nextRays.row(at) = created[c].transpose();
      std::uint64_t* bits = nextTight.data() + static_cast<std::size_t>(at) * words_;
      for (const std::uint32_t q : createdTight[c]) bits[q / 64] |= std::uint64_t{1} << (q % 64);
    }
    rays_ = std::move(nextRays);
    tight_ = std::move(nextTight);
  }
  for (DdIndex r = 0; r < rays_.rows(); ++r)  // rays on the hyperplane (old zero rays and the new ones) are tight on a
    if (std::abs(rays_.row(r).dot(a)) <= tolerance::kExtremeRayZero)
      tight_[static_cast<std::size_t>(r) * words_ + p / 64] |= std::uint64_t{1} << (p % 64);
}

RayProducts rayProducts(const DoubleDescription& cone, const Vector& u) {
  return {cone.rays() * u, cone.lineality() * u};
}

std::optional<Vector> coneWitness(const DoubleDescription& cone, const Matrix& D, const Vector& u) {
  if (!cone.active()) return std::nullopt;
  const Matrix none(0, cone.dimension());
  const Vector uLineality = cone.lineality() * u;
  if (uLineality.norm() > kRayWitnessMargin) {
    Vector w = negatedLinealityPart(cone.lineality(), uLineality);
    if (checkedDdWitness(w, u, D, none)) return w;
  }
  if (cone.rayCount() == 0) return std::nullopt;
  const Vector uRays = cone.rays() * u;
  DdIndex best = 0;
  uRays.minCoeff(&best);
  Vector w = cone.rays().row(best).transpose();
  if (checkedDdWitness(w, u, D, none)) return w;
  return std::nullopt;
}

ExtendedCone::ExtendedCone(const DoubleDescription& base, const Matrix& D, const Matrix& A)
    : cone_(&base), D_(D), A_(A) {
  if (A.rows() > 1) {
    copy_.emplace(base);
    for (DdIndex i = 0; i + 1 < A.rows(); ++i) copy_->addRow(A.row(i).transpose());
    cone_ = &*copy_;
  }
  usable_ = cone_->active() && A.rows() > 0;
  if (!usable_) return;
  v_ = A.row(A.rows() - 1).transpose();
  alpha_ = cone_->rays() * v_;
  vLineality_ = cone_->lineality() * v_;
  vNorm_ = vLineality_.norm();
  split_ = cone_->lineality().rows() > 0 && vNorm_ > tolerance::kRank;
  if (split_) l0_ = cone_->lineality().transpose() * vLineality_ / vNorm_;
}

std::optional<Vector> ExtendedCone::witnessAgainst(const Vector& u, const Vector& uRaysIn,
                                                   const Vector& uLinealityIn) const {
  if (!usable_) return std::nullopt;
  Vector ownRays, ownLineality;
  if (copy_) {
    ownRays = cone_->rays() * u;
    ownLineality = cone_->lineality() * u;
  }
  const Vector& uRays = copy_ ? ownRays : uRaysIn;
  const Vector& uLineality = copy_ ? ownLineality : uLinealityIn;
  const Matrix& L = cone_->lineality();
  const Matrix& R = cone_->rays();
  const double zero = tolerance::kExtremeRayZero;

  if (split_) {  // generators: L' = span(L) ∩ l₀^⊥, l₀, and r − (α_r/‖P_L v‖) l₀
    const double ul0 = vLineality_.dot(uLineality) / vNorm_;
    const double rest = uLineality.squaredNorm() - ul0 * ul0;  // ‖P_{L'} u‖²
    if (rest > kRayWitnessMargin * kRayWitnessMargin) {
      Vector w = negatedLinealityPart(L, uLineality) + ul0 * l0_;
      if (checkedDdWitness(w, u, D_, A_)) return w;
    }
    if (ul0 < 0.0) {
      Vector w = l0_;
      if (checkedDdWitness(w, u, D_, A_)) return w;
    }
    DdIndex best = -1;
    double bestValue = 0.0;
    for (DdIndex r = 0; r < R.rows(); ++r) {
      const double value = uRays(r) - (alpha_(r) / vNorm_) * ul0;
      if (value < bestValue) {
        bestValue = value;
        best = r;
      }
    }
    if (best >= 0) {
      Vector w = R.row(best).transpose() - (alpha_(best) / vNorm_) * l0_;
      if (checkedDdWitness(w, u, D_, A_)) return w;
    }
    return std::nullopt;
  }

  // v ⊥ span(L): generators L, the rays with v·r ≥ 0, and the pairs (p, n) on v's hyperplane.
  if (uLineality.size() > 0 && uLineality.norm() > kRayWitnessMargin) {
    Vector w = negatedLinealityPart(L, uLineality);
    if (checkedDdWitness(w, u, D_, A_)) return w;
  }
  DdIndex bestRay = -1, bestPlus = -1, bestMinus = -1;
  double rayValue = 0.0, plusRatio = kDdInfinity, minusRatio = kDdInfinity;
  for (DdIndex r = 0; r < R.rows(); ++r) {
    const double a = alpha_(r), b = uRays(r);
    if (a >= -zero && b < rayValue) {
      rayValue = b;
      bestRay = r;
    }
    if (a > zero && b / a < plusRatio) {
      plusRatio = b / a;
      bestPlus = r;
    }
    if (a < -zero && b / -a < minusRatio) {
      minusRatio = b / -a;
      bestMinus = r;
    }
  }
  if (bestRay >= 0) {
    Vector w = R.row(bestRay).transpose();
    if (checkedDdWitness(w, u, D_, A_)) return w;
  }
  if (bestPlus >= 0 && bestMinus >= 0 && plusRatio + minusRatio < 0.0) {
    Vector w = alpha_(bestPlus) * R.row(bestMinus).transpose() - alpha_(bestMinus) * R.row(bestPlus).transpose();
    if (checkedDdWitness(w, u, D_, A_)) return w;
  }
  return std::nullopt;
}

}  // namespace hscot
