#include "hscot/feedback/Comparison.hpp"

#include "hscot/core/Error.hpp"
#include "hscot/core/Tolerances.hpp"
#include "hscot/feedback/Teacher.hpp"

namespace hscot {

std::vector<Atom> generateComparisonAtoms(const TrajectoryPool& pool, const Vector& trueReward, int environment,
                                          int queries, double beta, Rng& rng) {
  if (queries < 0) throwInvalid("generateComparisonAtoms: queries is {}, expected ≥ 0", queries);
  if (!pool.empty())
    requireEqual(trueReward.size(), static_cast<Eigen::Index>(pool.featureDim()),
                 "generateComparisonAtoms: true reward entries");
  std::vector<Atom> atoms;
  const auto n = static_cast<std::uint64_t>(pool.size());
  if (n < 2) return atoms;
  for (int q = 0; q < queries; ++q) {
    // i uniform on [0, n); j uniform on the other n − 1 indices.
    const auto i = static_cast<int>(rng.below(n));
    auto j = static_cast<int>(rng.below(n - 1));
    if (j >= i) ++j;
    const double gain = pool.returnOf(i) - pool.returnOf(j);
    if (gain == 0.0) continue;  // an exact tie: no preference, the query is consumed
    const BinaryChoice choice = sampleBinaryChoice(beta, gain, rng);
    const int preferred = choice == BinaryChoice::First ? i : j;
    const int other = choice == BinaryChoice::First ? j : i;
    Vector v = (pool.feature(preferred) - pool.feature(other)).transpose();
    if (v.norm() < tolerance::kZeroRow) continue;
    Atom atom;
    atom.environment = environment;
    atom.modality = Modality::Comparison;
    atom.payload = ComparisonAtom{preferred, other};
    atom.rows.push_back(std::move(v));
    atom.beta = beta;
    atom.consistentWithTruth = rowsConsistentWith(atom.rows, trueReward);
    atoms.push_back(std::move(atom));
  }
  return atoms;
}

}  // namespace hscot
