// The correction question (queries/QuestionDescriptor.hpp): "Improve this" of the atom's rollout ξ_R.
//
//   shows    the rollout
//   answer   a new path ξ_c from its start of 1..max_length steps, or keep
//   rows     a path: Φ(ξ_c) − Φ(ξ_R) (feedback/Correction.hpp);  keep: none
//   options  keep with Φ(ξ_R), and the estimate's optimal path from the rollout's start (none while no estimate)
//   respond  the respondent's path: from the rollout's start, an optimal action at each state (the first of the
//            tied) and its most likely successor, until a terminal state or max_length steps; offered when the
//            model decides for it on g = R(path) − R(rollout), else "keep"

#include "hscot/core/Error.hpp"
#include "hscot/queries/QuestionDescriptor.hpp"
#include "hscot/queries/SimulatedRespondent.hpp"

#include <algorithm>

namespace hscot {
namespace correction_question {

using Kind = QueryAnswer::Kind;

std::vector<QuestionDraft> drafts(const DraftInput& in) {
  const auto& payload = std::get<CorrectionAtom>(in.atom.payload);
  QuestionDraft draft{emptyQuery(Modality::Correction, in.environment), {}};
  draft.query.trajectories = {{"rollout", in.pool.trajectory(payload.rollout)}};
  draft.query.maxLength = std::max(in.maxLength, payload.corrected.length());
  draft.designed.kind = Kind::Path;
  draft.designed.path = payload.corrected;
  return {std::move(draft)};
}

nlohmann::ordered_json answerShape(const Query& q) {
  return {{"kind", "path"}, {"start", q.trajectories.front().trajectory.start()}, {"max_length", q.maxLength}};
}

void validate(const QueryAnswer& a, const Query& q, const Mdp&, std::string_view where) {
  if (a.kind == Kind::Path) {
    const StateId start = q.trajectories.front().trajectory.start();
    if (a.path->start() != start)
      throwInvalid("{} ({}): the corrected path starts at state {}, the rollout at {}", where, q.id, a.path->start(),
                   start);
  } else if (a.kind != Kind::Keep) {
    throwInvalid("{} ({}): a correction query takes \"path\" or \"keep\": true", where, q.id);
  }
}

std::vector<Vector> rows(const QueryAnswer& answer, const Query& query, const AnswerContext& context) {
  std::vector<Vector> out;
  if (answer.kind == Kind::Path)
    addPreferenceRow(out, discountedFeatureCount(context.mdp, *answer.path),
                     discountedFeatureCount(context.mdp, query.trajectories[0].trajectory));
  return out;
}

std::vector<AnswerOption> options(const Query& q, const AnswerContext& context) {
  std::vector<AnswerOption> out;
  const Trajectory& rollout = q.trajectories[0].trajectory;
  QueryAnswer a;
  a.id = q.id;
  a.kind = Kind::Keep;
  out.push_back({a, discountedFeatureCount(context.mdp, rollout), {}});
  if (context.solved) {
    const Trajectory path = optimalPath(context.mdp, context.solved->optimal.optimalActions, rollout.start(),
                                        q.maxLength);
    if (path.length() >= 1 && !(path == rollout)) {
      a.kind = Kind::Path;
      a.path = path;
      out.push_back({a, discountedFeatureCount(context.mdp, path), rows(a, q, context)});
    }
  }
  return out;
}

QueryAnswer simulate(const Query& q, const RespondentInput& in, Rng& rng) {
  const Trajectory& rollout = q.trajectories[0].trajectory;
  const Trajectory path = optimalPath(in.mdp, in.solved.optimal.optimalActions, rollout.start(), q.maxLength);
  const auto ret = [&](const Trajectory& t) { return in.trueReward.dot(discountedFeatureCount(in.mdp, t)); };
  const double g = path.length() >= 1 ? ret(path) - ret(rollout) : 0.0;
  const BinaryDecision d = decideBinary(in.teacher, g, g, rng);
  QueryAnswer a;
  a.id = q.id;
  a.kind = d.answer == BinaryAnswer::First ? Kind::Path : Kind::Keep;
  if (a.kind == Kind::Path) a.path = path;
  return a;
}

}  // namespace correction_question

template <>
const QuestionDescriptor& questionDescriptorOf<CorrectionAtom>() {
  static const QuestionDescriptor descriptor{
      .modality = Modality::Correction,
      .prompt = "Improve this",
      .title = "Correction",
      .instructions = "The robot's path is dashed. Show a better one from its start, step by step, or keep it as it "
                      "is.",
      .answerKind = "path",
      .askedAtState = false,
      .minTrajectories = 1,
      .maxTrajectories = 1,
      .letteredTrajectories = false,
      .maxLength = true,
      .drafts = &correction_question::drafts,
      .answerShape = &correction_question::answerShape,
      .validate = &correction_question::validate,
      .rows = &correction_question::rows,
      .demonstrated = nullptr,
      .options = &correction_question::options,
      .simulate = &correction_question::simulate,
  };
  return descriptor;
}

}  // namespace hscot
