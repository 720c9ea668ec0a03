// Simulated respondents (include/hscot/queries/SimulatedRespondent.hpp).

#include "hscot/queries/SimulatedRespondent.hpp"

#include "hscot/core/Error.hpp"
#include "hscot/core/Rng.hpp"
#include "hscot/env/SolvedFamily.hpp"
#include "hscot/feedback/EStop.hpp"
#include "hscot/core/AtomicFile.hpp"
#include "hscot/core/JsonInput.hpp"
#include "hscot/queries/QueryExport.hpp"
#include "hscot/queries/QueryJson.hpp"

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
  const auto solvedOf = [&](const Query& q) -> const SolvedEnvironment& { return solved[set.environmentPosition(q)]; };
  const auto ret = [&](const Query& q, const Trajectory& t) {
    return trueReward.dot(discountedFeatureCount(set.environmentOf(q).mdp, t));
  };

  AnswerSheet sheet;
  sheet.exportId = set.exportId;
  sheet.respondent = "simulated " + toString(teacher) + " seed " + std::to_string(seed);
  const Rng root(seed);
  for (std::size_t i = 0; i < set.queries.size(); ++i) {
    const Query& q = set.queries[i];
    Rng rng = root.child("respondent", {places.empty() ? i : places[i]});
    const Mdp& mdp = set.environmentOf(q).mdp;
    QueryAnswer a;
    a.id = q.id;
    switch (q.modality) {
      case Modality::Demonstration: {
        const SolvedEnvironment& s = solvedOf(q);
        const std::vector<ActionId>& best = s.optimal.optimalActions[static_cast<std::size_t>(q.state)];
        a.kind = QueryAnswer::Kind::Action;
        if (teacher.kind == TeacherModelKind::Boltzmann) {
          const auto qs = s.optimal.q.row(q.state);
          std::vector<double> weights(static_cast<std::size_t>(mdp.numActions()));
          for (ActionId b = 0; b < mdp.numActions(); ++b)
            weights[static_cast<std::size_t>(b)] = std::exp(teacher.beta() * (qs(b) - qs.maxCoeff()));
          a.action = static_cast<ActionId>(rng.categorical(weights));
        } else {
          a.action = best[static_cast<std::size_t>(rng.below(best.size()))];
          if (mistakeStrikes(teacher, rng) && mdp.numActions() > 1) {
            const auto other = static_cast<ActionId>(rng.below(static_cast<std::uint64_t>(mdp.numActions() - 1)));
            a.action = other >= a.action ? other + 1 : other;
          }
        }
        break;
      }
      case Modality::Comparison: {
        const double g = ret(q, q.trajectories[0].trajectory) - ret(q, q.trajectories[1].trajectory);
        const BinaryDecision d = decideBinary(teacher, g, g, rng);
        a.kind = QueryAnswer::Kind::Choice;
        a.choice = d.answer == BinaryAnswer::First    ? ComparisonChoice::A
                   : d.answer == BinaryAnswer::Second ? ComparisonChoice::B
                                                      : ComparisonChoice::Equal;
        break;
      }
      case Modality::EStop: {
        const Trajectory& rollout = q.trajectories[0].trajectory;
        const HaltChoice best = bestHalt(mdp, rollout.states(), trueReward, set.settings.estopHalt);
        const int length = rollout.length();
        int answer = best.gain > 0.0 ? best.haltTime : length;  // length stands for "never"
        if (teacher.kind == TeacherModelKind::Mistake) {
          if (mistakeStrikes(teacher, rng)) {
            const auto other = static_cast<int>(rng.below(static_cast<std::uint64_t>(length)));
            answer = other >= answer ? other + 1 : other;
          }
        } else if (best.gain != 0.0) {
          answer = decideBinary(teacher, best.gain, best.gain, rng).answer == BinaryAnswer::First ? best.haltTime
                                                                                                    : length;
        }
        a.kind = answer == length ? QueryAnswer::Kind::Never : QueryAnswer::Kind::Stop;
        a.stop = answer == length ? 0 : answer;
        break;
      }
      case Modality::Correction: {
        const Trajectory& rollout = q.trajectories[0].trajectory;
        const Trajectory path = optimalPath(mdp, solvedOf(q).optimal.optimalActions, rollout.start(), q.maxLength);
        const double g = path.length() >= 1 ? ret(q, path) - ret(q, rollout) : 0.0;
        const BinaryDecision d = decideBinary(teacher, g, g, rng);
        a.kind = d.answer == BinaryAnswer::First ? QueryAnswer::Kind::Path : QueryAnswer::Kind::Keep;
        if (a.kind == QueryAnswer::Kind::Path) a.path = path;
        break;
      }
    }
    sheet.answers.push_back(std::move(a));
  }
  return sheet;
}

AnswerSheet simulateAnswerFile(const std::filesystem::path& folder, const TeacherModel& teacher, std::uint64_t seed,
                               const std::filesystem::path& out) {
  namespace fs = std::filesystem;
  const QuerySet shown = readQuerySet(folder / "queries.json");
  // The design belongs to the pool in a question pool, to the queries otherwise.
  const bool pool = fs::exists(folder / "candidates.json");
  const QuerySet reference = pool ? readQuerySet(folder / "candidates.json") : shown;
  const fs::path designFile = folder / "design.json";
  if (!fs::exists(designFile))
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
