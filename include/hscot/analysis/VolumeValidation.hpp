#pragma once
// `hscot analyze volume`: the G(D) estimators (analysis/ConeVolume.hpp) side by side on cones with known volumes and
// on real gBECs.
//   closed forms  a half-space (G = 1/2) and the non-negative orthant (G = 2^−d), d = 2..6;
//   random cones  d = 2 and 3: m random unit rows, each flipped to the side of a random direction c (so c is inside
//                 and the interior is not empty); exact value against both estimators;
//   thin cubes    d = 4..6: rows sin θ·c ± cos θ·b_j (b_j an orthonormal basis of c^⊥), i.e. the cone over a cube of
//                 half-side tan θ: G = P(|g_j| ≤ tan θ · g_0 ∀j, g_0 > 0) for g ~ N(0, I)
//                     = ∫_0^∞ φ(x) erf(x tan θ / √2)^{d−1} dx,
//                 integrated numerically (composite Simpson, 20 000 panels on [0, 40]); plain sampling finds almost
//                 nothing there, hit-and-run does;
//   gBECs         the optimal-demonstration gBEC of the first environment of GridWorld and LavaWorld (d = 4).
// A case "agrees" when the reference value lies in the estimator's interval.
#include "hscot/analysis/ConeVolume.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace hscot {

struct VolumeCase {
  std::string name;
  int dimension = 0;
  int rows = 0;
  double reference = std::numeric_limits<double>::quiet_NaN();  ///< exact (closed form, arcs, Girard, quadrature)
  std::string referenceKind;                                     ///< "closed form", "exact", "quadrature", "none"
  VolumeEstimate sampling;
  VolumeEstimate hitAndRun;
  double samplingSeconds = 0.0;
  double hitAndRunSeconds = 0.0;
};

struct VolumeValidationOptions {
  std::uint64_t seed = 1337;
  int randomCones = 5;  ///< per dimension 2 and 3
  SamplingVolumeOptions sampling{20'000, 2'000'000, 0.02, 1.959963984540054};
  HitAndRunVolumeOptions hitAndRun;
  bool gbecs = true;
};

struct VolumeValidationResult {
  VolumeValidationOptions options;
  std::vector<VolumeCase> cases;
};

/// G of the cube cone of half-angle θ in d dimensions (the quadrature above).
[[nodiscard]] double cubeConeVolume(int dimension, double theta);
/// Its rows (2(d − 1) × d) around c = e_0.
[[nodiscard]] Matrix cubeConeRows(int dimension, double theta);

[[nodiscard]] VolumeValidationResult runVolumeValidation(const VolumeValidationOptions& options = {});

[[nodiscard]] nlohmann::ordered_json toJson(const VolumeValidationResult& result);
[[nodiscard]] std::string toCsv(const VolumeValidationResult& result);

}  // namespace hscot
