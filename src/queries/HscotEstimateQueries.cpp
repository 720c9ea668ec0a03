// The hscot-estimate strategy (include/hscot/queries/ActiveQueries.hpp): HSCOT planned as if the estimate ŵ were the
// true reward. Every unanswered pool query answered rationally under ŵ becomes an atom of its environment; the
// universe of those atoms is built and HSCOT (teaching/TeacherRegistry.hpp "hscot") teaches it; its atoms are asked in
// HSCOT's order, then random queries if HSCOT's set is shorter than the batch.

#include "hscot/constraints/Universe.hpp"
#include "hscot/queries/ActiveQueries.hpp"
#include "hscot/teaching/TeacherRegistry.hpp"

#include <map>

namespace hscot::detail {
namespace {

std::vector<std::size_t> pickByHscotEstimate(const ActiveState& state) {
  const int d = static_cast<int>(state.estimate.size());
  CandidateAtoms candidates;
  std::map<int, std::size_t> slot;  // environment → position in candidates.environments
  std::vector<std::vector<std::size_t>> poolIndex;  // [environment slot][atom] → pool query
  for (const QueryEnvironment& env : state.pool.environments) {
    slot[env.environment] = candidates.environments.size();
    EnvironmentCandidates c;
    c.environment = static_cast<int>(candidates.environments.size());
    c.familyIndex = env.familyIndex;
    candidates.environments.push_back(std::move(c));
    poolIndex.emplace_back();
  }
  for (std::size_t i = 0; i < state.options.size(); ++i) {
    if (state.answered[i]) continue;
    const AnswerOption& best = state.options[i][rationalOption(state.options[i], state.estimate)];
    if (best.rows.empty()) continue;
    const Query& q = state.pool.queries[i];
    const std::size_t k = slot.at(q.environment);
    Atom atom;
    atom.environment = static_cast<int>(k);
    atom.payload = ComparisonAtom{};  // the universe and HSCOT read rows and environments only
    atom.rows = best.rows;
    candidates.environments[k].atoms.push_back(std::move(atom));
    poolIndex[k].push_back(i);
  }
  for (EnvironmentCandidates& c : candidates.environments) {
    c.modalityRange[Modality::Comparison] = {0, static_cast<int>(c.atoms.size())};
    candidates.atoms[Modality::Comparison] += c.atoms.size();
  }
  std::vector<std::size_t> out;
  if (candidates.totalAtoms() > 0) {
    const ConstraintUniverse universe = buildConstraintUniverse(candidates, d, state.solver);
    const TeacherOutput taught = teacherNamed("hscot").teach(TeacherInput{candidates, universe, state.solver});
    for (const ChosenAtom& a : taught.teaching.atoms) {
      if (out.size() >= state.batch) break;
      out.push_back(poolIndex[static_cast<std::size_t>(a.environment)][static_cast<std::size_t>(a.atom)]);
    }
  }
  if (out.size() < state.batch)
    for (const std::size_t i : randomUnanswered(state, state.batch - out.size(), out)) out.push_back(i);
  return out;
}

}  // namespace

QueryStrategyEntry hscotEstimateQueries() {
  return {"hscot-estimate", "HSCOT's teaching set planned as if the estimate were the true reward",
          pickByHscotEstimate};
}

}  // namespace hscot::detail
