#include "hscot/teaching/KFoldHscot.hpp"

#include "hscot/core/Error.hpp"
#include "hscot/teaching/Hscot.hpp"
#include "hscot/teaching/SetCover.hpp"
#include "hscot/teaching/TeacherRegistry.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <numeric>

namespace hscot {

std::vector<std::vector<std::vector<int>>> attestedElements(const CandidateAtoms& candidates,
                                                           const ConstraintUniverse& universe, double supportDegrees) {
  if (!(supportDegrees >= 0.0 && supportDegrees < 90.0))
    throwInvalid("k-fold HSCOT: support angle {}°, expected 0 ≤ θ < 90", supportDegrees);
  checkUniverseMatches(candidates, universe);
  std::vector<std::vector<std::vector<int>>> attested = universe.atomElements;  // θ = 0: exactly the elements produced
  if (supportDegrees == 0.0) return attested;
  const Matrix elements = universe.elementRows().rowwise().normalized();
  const double threshold = std::cos(supportDegrees * std::numbers::pi / 180.0);
  for (std::size_t k = 0; k < candidates.environments.size(); ++k) {
    const std::vector<Atom>& atoms = candidates.environments[k].atoms;
    for (std::size_t a = 0; a < atoms.size(); ++a) {
      std::vector<int>& list = attested[k][a];
      for (const Vector& row : atoms[a].rows) {
        const Vector cosines = elements * row.normalized();  // |cos| of the row with every element of U
        for (Eigen::Index e = 0; e < cosines.size(); ++e)
          if (std::abs(cosines(e)) >= threshold) list.push_back(static_cast<int>(e));
      }
      std::sort(list.begin(), list.end());
      list.erase(std::unique(list.begin(), list.end()), list.end());
    }
  }
  return attested;
}

KFoldHscotResult teachKFoldHscot(const CandidateAtoms& candidates, const ConstraintUniverse& universe,
                                 int multiplicity, double supportDegrees) {
  if (multiplicity < 1 || multiplicity > kMaxCoverMultiplicity)
    throwInvalid("k-fold HSCOT: k = {}, expected 1..{}", multiplicity, kMaxCoverMultiplicity);
  const std::vector<std::vector<std::vector<int>>> attested = attestedElements(candidates, universe, supportDegrees);
  std::vector<int> everything(universe.size());
  std::iota(everything.begin(), everything.end(), 0);
  const int n = static_cast<int>(universe.size());

  // Stage 1: environments as multisets of their atoms' elements.
  std::vector<std::vector<int>> environments(candidates.environments.size());
  for (std::size_t k = 0; k < environments.size(); ++k)
    for (const std::vector<int>& elements : attested[k])
      environments[k].insert(environments[k].end(), elements.begin(), elements.end());
  const SetCoverResult stage1 = greedySetMulticover(environments, everything, n, multiplicity);

  // Stage 2: atoms of the selected environments.
  const std::vector<ChosenAtom> pool = atomsOfEnvironments(candidates, stage1.chosen);
  std::vector<std::vector<int>> atoms;
  atoms.reserve(pool.size());
  for (const ChosenAtom& a : pool)
    atoms.push_back(attested[static_cast<std::size_t>(a.environment)][static_cast<std::size_t>(a.atom)]);
  const SetCoverResult stage2 = greedySetMulticover(atoms, everything, n, multiplicity);

  KFoldHscotResult result;
  result.multiplicity = multiplicity;
  result.teaching.selectedEnvironments = stage1.chosen;
  for (const int i : stage2.chosen) result.teaching.atoms.push_back(pool[static_cast<std::size_t>(i)]);
  result.teaching.uncoveredElements = stage2.uncovered;
  result.teaching.complete = stage2.complete();
  result.shortElements = stage2.uncovered.size();
  for (const int m : stage2.missing) result.missingCovers += m;
  return result;
}

double outvotedProbability(int k, double p) {
  if (k < 1) throwInvalid("outvotedProbability: k = {}, expected ≥ 1", k);
  if (!(p >= 0.0 && p <= 1.0)) throwInvalid("outvotedProbability: p = {}, expected 0 ≤ p ≤ 1", p);
  double total = 0.0;
  for (int j = (k + 1) / 2; j <= k; ++j) {
    // C(k, j) p^j (1 − p)^{k−j}, from lgamma to stay finite for every k ≤ the cap.
    const double logChoose = std::lgamma(k + 1.0) - std::lgamma(j + 1.0) - std::lgamma(k - j + 1.0);
    total += std::exp(logChoose) * std::pow(p, j) * std::pow(1.0 - p, k - j);
  }
  return std::min(total, 1.0);
}

int coverMultiplicityFor(double mistakeRate, std::size_t elements, double risk) {
  if (!(mistakeRate >= 0.0 && mistakeRate < 0.5))
    throwInvalid("mistake rate {}, expected 0 ≤ p < 0.5 (a majority of answers right)",
                 mistakeRate);
  if (!(risk > 0.0 && risk < 1.0)) throwInvalid("risk {}, expected 0 < risk < 1", risk);
  if (mistakeRate == 0.0 || elements == 0) return 1;
  for (int k = 1; k <= kMaxCoverMultiplicity; k += 2)
    if (static_cast<double>(elements) * outvotedProbability(k, mistakeRate) <= risk) return k;
  throwInvalid("no odd k ≤ {} keeps {} elements outvoted with probability ≤ {} at p = {}",
               kMaxCoverMultiplicity, elements, risk, mistakeRate);
}

namespace {

/// k and θ. expected_mistake_rate chooses k instead of cover_multiplicity (a config sets one of them: checked beside,
/// config/CellConfig.cpp); the cell turns it into k by coverMultiplicityFor once |U| is known.
constexpr std::array<TeacherOption, 3> kKFoldOptions{{
    {.name = "cover_multiplicity",
     .field = &TeacherOptions::coverMultiplicity,
     .doc = "k: every element of U covered by k distinct atoms (docs/teaching.md)",
     .min = inclusive(1.0),
     .max = inclusive(kMaxCoverMultiplicity),
     .echo = OptionEcho::Always},
    {.name = "support_degrees",
     .field = &TeacherOptions::supportDegrees,
     .doc = "an atom also attests the elements of U within this angle of ± its rows (0: only the elements it produces)",
     .min = inclusive(0.0),
     .max = exclusive(90.0),
     .note = "an angle in degrees",
     .echo = OptionEcho::Always},
    {.name = "expected_mistake_rate",
     .field = &TeacherOptions::expectedMistakeRate,
     .doc = "instead of k: the expected rate p of wrong answers; the cell takes the smallest odd k with "
            "|U|·P(Bin(k, p) ≥ ⌈k/2⌉) ≤ 0.05",
     .min = inclusive(0.0),
     .max = exclusive(0.5),
     .note = "a majority of answers right",
     .echo = OptionEcho::Always},
}};

}  // namespace

TeacherEntry kFoldHscotTeacher() {
  return {.name = "hscot-kfold",
          .label = "HSCOT k-fold",
          .description = "HSCOT with every element of U covered by k distinct atoms (teaching.cover_multiplicity)",
          .options = kKFoldOptions,
          .teach = [](const TeacherInput& in) {
            const KFoldHscotResult taught = teachKFoldHscot(in.candidates, in.universe, in.options.coverMultiplicity,
                                                            in.options.supportDegrees);
            TeacherOutput out;
            out.teaching = taught.teaching;
            out.facts["cover_multiplicity"] = taught.multiplicity;
            out.facts["support_degrees"] = in.options.supportDegrees;
            out.facts["short_elements"] = taught.shortElements;
            out.facts["missing_covers"] = taught.missingCovers;
            return out;
          }};
}

}  // namespace hscot
