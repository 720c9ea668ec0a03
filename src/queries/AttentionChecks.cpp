// Attention checks (include/hscot/queries/AttentionChecks.hpp).

#include "hscot/queries/AttentionChecks.hpp"

#include "hscot/core/Error.hpp"
#include "hscot/queries/QuestionDescriptor.hpp"

#include <algorithm>
#include <set>

namespace hscot {

std::vector<ChosenAtom> attentionCheckAtoms(const CellResult& cell, const std::vector<ChosenAtom>& taught,
                                            int count) {
  if (count <= 0) return {};
  const Vector& w = cell.family.trueReward;
  const double wNorm = w.norm();
  const std::set<ChosenAtom> skip(taught.begin(), taught.end());
  struct Candidate {
    double gap;
    ChosenAtom atom;
  };
  std::vector<Candidate> candidates;
  for (const EnvironmentCandidates& env : cell.candidates.environments)
    for (std::size_t a = 0; a < env.atoms.size(); ++a) {
      const Atom& atom = env.atoms[a];
      const ChosenAtom chosen{env.environment, static_cast<int>(a)};
      // A check is a choice between two paths (its question's answer kind), answered strictly by the rational
      // teacher: one row, consistent with w*.
      if (questionDescriptor(atom.modality()).answerKind != "choice" || skip.count(chosen) || atom.rows.size() != 1 ||
          atom.answer != TeacherAnswer::AsRational || !atom.consistentWithTruth)
        continue;
      const Vector& v = atom.rows.front();
      const double scale = wNorm * v.norm();
      if (!(scale > 0.0)) continue;
      const double gap = w.dot(v) / scale;
      if (gap > kMinAttentionGap) candidates.push_back({gap, chosen});
    }
  if (static_cast<int>(candidates.size()) < count)
    throwInvalid("study.attention_checks: {} asked, but the cell has {} comparison(s) outside the teaching set with "
                 "a strict answer (attention checks are comparisons)", count, candidates.size());
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& a, const Candidate& b) { return a.gap > b.gap; });
  std::vector<ChosenAtom> out;
  for (int i = 0; i < count; ++i) out.push_back(candidates[static_cast<std::size_t>(i)].atom);
  return out;
}

}  // namespace hscot
