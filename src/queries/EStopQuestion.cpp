// The E-stop question (queries/QuestionDescriptor.hpp): "Where would you stop this?" of the atom's rollout ξ_R.
//
//   shows    the rollout
//   answer   a stop step t ∈ [0, L−1] (the robot then does what the cell's halt semantics say after s_t), or never
//   rows     stop at t: Φ(ξ_halted,t) − Φ(ξ_R) (feedback/EStop.hpp);  never: none (as the teacher who lets a rollout
//            run gives no atom)
//   options  each stop step t with value Φ(ξ_halted,t), and never with Φ(ξ_R)
//   respond  t*, the best halt time (feedback/EStop.hpp bestHalt) with gain g: stop at t* when the model decides for
//            halting on g, else never; mistake:p replaces the rational answer by one of the L others, uniformly

#include "hscot/core/Cancellation.hpp"
#include "hscot/core/Error.hpp"
#include "hscot/feedback/EStop.hpp"
#include "hscot/queries/QuestionDescriptor.hpp"

namespace hscot {
namespace estop_question {

using Kind = QueryAnswer::Kind;

std::vector<QuestionDraft> drafts(const DraftInput& in) {
  const auto& payload = std::get<EStopAtom>(in.atom.payload);
  QuestionDraft draft{emptyQuery(Modality::EStop, in.environment), {}};
  draft.query.trajectories = {{"rollout", in.pool.trajectory(payload.rollout)}};
  draft.designed.kind = Kind::Stop;
  draft.designed.stop = payload.haltTime;
  return {std::move(draft)};
}

nlohmann::ordered_json answerShape(const Query& q) {
  return {{"kind", "stop"}, {"first", 0}, {"last", q.trajectories.front().trajectory.length() - 1}, {"never", true}};
}

void validate(const QueryAnswer& a, const Query& q, const Mdp&, std::string_view where) {
  const int last = q.trajectories.front().trajectory.length() - 1;
  if (a.kind == Kind::Stop) {
    if (a.stop < 0 || a.stop > last)
      throwInvalid("{} ({}): stop step {} is out of range (0..{}, or \"never\")", where, q.id, a.stop, last);
  } else if (a.kind != Kind::Never) {
    throwInvalid("{} ({}): a estop query takes \"stop\": a step or \"never\"", where, q.id);
  }
}

std::vector<Vector> rows(const QueryAnswer& answer, const Query& query, const AnswerContext& context) {
  std::vector<Vector> out;
  if (answer.kind != Kind::Stop) return out;
  const auto states = query.trajectories[0].trajectory.states();
  Vector v = estopRow(context.mdp, states, answer.stop, context.settings.estopHalt);
  if (!isCancellation(v.norm(), estopRowOperandNorm(context.mdp, states, answer.stop, context.settings.estopHalt)))
    out.push_back(std::move(v));
  return out;
}

std::vector<AnswerOption> options(const Query& q, const AnswerContext& context) {
  std::vector<AnswerOption> out;
  const Trajectory& rollout = q.trajectories[0].trajectory;
  QueryAnswer a;
  a.id = q.id;
  a.kind = Kind::Stop;
  for (int t = 0; t < rollout.length(); ++t) {
    a.stop = t;
    out.push_back({a, haltedFeatureCount(context.mdp, rollout.states(), t, context.settings.estopHalt),
                   rows(a, q, context)});
  }
  a.kind = Kind::Never;
  a.stop = 0;
  out.push_back({a, discountedFeatureCount(context.mdp, rollout), {}});
  return out;
}

QueryAnswer simulate(const Query& q, const RespondentInput& in, Rng& rng) {
  const Trajectory& rollout = q.trajectories[0].trajectory;
  const HaltChoice best = bestHalt(in.mdp, rollout.states(), in.trueReward, in.settings.estopHalt);
  const int length = rollout.length();
  int answer = best.gain > 0.0 ? best.haltTime : length;  // length stands for "never"
  if (in.teacher.kind == TeacherModelKind::Mistake) {
    if (mistakeStrikes(in.teacher, rng)) {
      const auto other = static_cast<int>(rng.below(static_cast<std::uint64_t>(length)));
      answer = other >= answer ? other + 1 : other;
    }
  } else if (best.gain != 0.0) {
    answer = decideBinary(in.teacher, best.gain, best.gain, rng).answer == BinaryAnswer::First ? best.haltTime : length;
  }
  QueryAnswer a;
  a.id = q.id;
  a.kind = answer == length ? Kind::Never : Kind::Stop;
  a.stop = answer == length ? 0 : answer;
  return a;
}

}  // namespace estop_question

template <>
const QuestionDescriptor& questionDescriptorOf<EStopAtom>() {
  static const QuestionDescriptor descriptor{
      .modality = Modality::EStop,
      .prompt = "Where would you stop this?",
      .title = "Stop",
      .instructions = "Play the robot's path (Space). Where should it stop? Press \"Stop here\" when it is where it "
                      "should stop, or \"Never stop it\" if the whole path is fine.",
      .answerKind = "stop",
      .askedAtState = false,
      .minTrajectories = 1,
      .maxTrajectories = 1,
      .letteredTrajectories = false,
      .maxLength = false,
      .drafts = &estop_question::drafts,
      .answerShape = &estop_question::answerShape,
      .validate = &estop_question::validate,
      .rows = &estop_question::rows,
      .demonstrated = nullptr,
      .options = &estop_question::options,
      .simulate = &estop_question::simulate,
  };
  return descriptor;
}

}  // namespace hscot
