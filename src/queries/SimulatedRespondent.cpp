// Simulated respondents (include/hscot/queries/SimulatedRespondent.hpp).

#include "hscot/queries/SimulatedRespondent.hpp"

#include "hscot/core/AtomicFile.hpp"
#include "hscot/core/Error.hpp"
#include "hscot/core/InputFile.hpp"
#include "hscot/core/JsonInput.hpp"
#include "hscot/core/Rng.hpp"
#include "hscot/env/SolvedFamily.hpp"
#include "hscot/queries/QueryExport.hpp"
#include "hscot/queries/QueryJson.hpp"
#include "hscot/queries/QuestionDescriptor.hpp"

#include <algorithm>
#include <cmath>

namespace hscot {

Trajectory optimalPath(const Mdp& mdp, const std::vector<std::vector<ActionId>>& optimalActions, StateId start,
                       int maxLength) {
  std::vector<StateId> states{start};
  std::vector<ActionId> actions;
  StateId s = start;
  while (!mdp.isTerminal(s) && static_cast<int>(actions.size()) < maxLength) {
    const ActionId a = optimalActions[static_cast<std::size_t>(s)].front();
    StateId next = s;
    double p = 0.0;
    for (const Transition& t : mdp.transitions(s, a))
      if (t.probability > p) p = t.probability, next = t.next;
    actions.push_back(a);
    states.push_back(next);
    s = next;
  }
  return Trajectory(std::move(states), std::move(actions), mdp.isTerminal(s));
}

AnswerSheet simulateAnswers(const QuerySet& set, const Vector& trueReward, const TeacherModel& teacher,
                            std::uint64_t seed, const std::vector<std::size_t>& places) {
  if (teacher.kind != TeacherModelKind::Rational && teacher.kind != TeacherModelKind::Boltzmann &&
      teacher.kind != TeacherModelKind::Mistake)
    throwInvalid("answers simulate: {} is not a respondent model (rational, boltzmann:BETA or mistake:P)",
                 toString(teacher));
  if (trueReward.size() != static_cast<Eigen::Index>(set.featureNames.size()) || !trueReward.allFinite())
    throwInvalid("answers simulate: the reward has {} entries, the queries have {} features", trueReward.size(),
                 set.featureNames.size());
  const std::vector<SolvedEnvironment> solved = solveQueryEnvironments(set.environments, trueReward, 1);
  AnswerSheet sheet;
  sheet.exportId = set.exportId;
  sheet.respondent = "simulated " + toString(teacher) + " seed " + std::to_string(seed);
  const Rng root(seed);
  for (std::size_t i = 0; i < set.queries.size(); ++i) {
    const Query& q = set.queries[i];
    Rng rng = root.child("respondent", {places.empty() ? i : places[i]});
    const RespondentInput input{set.environmentOf(q).mdp, solved[set.environmentPosition(q)], trueReward, teacher,
                                set.settings};
    QueryAnswer a = questionDescriptor(q.modality).simulate(q, input, rng);
    sheet.answers.push_back(std::move(a));
  }
  return sheet;
}

AnswerSheet simulateAnswerFile(const std::filesystem::path& folder, const TeacherModel& teacher, std::uint64_t seed,
                               const std::filesystem::path& out) {
  namespace fs = std::filesystem;
  const QuerySet shown = readQuerySet(folder / "queries.json");
  // The design belongs to the pool in a question pool, to the queries otherwise.
  const bool pool = isPresent(folder / "candidates.json");
  const QuerySet reference = pool ? readQuerySet(folder / "candidates.json") : shown;
  const fs::path designFile = folder / "design.json";
  if (!isPresent(designFile))
    throwInvalid("answers simulate: {} has no design.json (no known reward)", folder.string());
  const QueryDesign design =
      designFromJson(parseJsonDocument(readTextFile(designFile), designFile.string()), designFile.string(), reference);
  if (!design.trueReward)
    throwInvalid("answers simulate: {} records no true reward to answer with", designFile.string());
  std::vector<std::size_t> places;
  for (const Query& q : shown.queries) {
    for (std::size_t i = 0; i < reference.queries.size(); ++i)
      if (reference.queries[i].id == q.id) places.push_back(i);
  }
  const AnswerSheet sheet = simulateAnswers(shown, *design.trueReward, teacher, seed, places);
  writeFileAtomically(out, answerSheetJson(sheet).dump(1) + "\n");
  return sheet;
}


}  // namespace hscot
