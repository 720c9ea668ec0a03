// The comparison question (queries/QuestionDescriptor.hpp): "Which is better?" of two trajectories A and B.
//
//   shows    the atom's two pool trajectories in a random order (a "can't tell" pair keeps the teacher's order, so
//            its rows come in the atom's order)
//   answer   "A", "B" or "equal" (equally good; "can't tell" is a skip, queries/Query.hpp, and gives no row)
//   rows     A: Φ(A) − Φ(B);  B: Φ(B) − Φ(A);  "equal": both (EqualAnswers::Pair) or none (feedback/Comparison.hpp)
//   options  A and B, with values Φ(A) and Φ(B)
//   respond  the teacher model's binary decision on g = R(A) − R(B) (a tie, g = 0, is "equal")

#include "hscot/core/Error.hpp"
#include "hscot/core/EnumNames.hpp"
#include "hscot/queries/QuestionDescriptor.hpp"

namespace hscot {
namespace comparison_question {

using Kind = QueryAnswer::Kind;

std::vector<QuestionDraft> drafts(const DraftInput& in) {
  const auto& payload = std::get<ComparisonAtom>(in.atom.payload);
  QuestionDraft draft{emptyQuery(Modality::Comparison, in.environment), {}};
  const bool equal = in.atom.answer == TeacherAnswer::Equal;
  const bool preferredFirst = equal || in.order.below(2) == 0;
  const int first = preferredFirst ? payload.preferred : payload.other;
  const int second = preferredFirst ? payload.other : payload.preferred;
  draft.query.trajectories = {{"A", in.pool.trajectory(first)}, {"B", in.pool.trajectory(second)}};
  draft.designed.kind = Kind::Choice;
  draft.designed.choice = equal ? ComparisonChoice::Equal : preferredFirst ? ComparisonChoice::A : ComparisonChoice::B;
  return {std::move(draft)};
}

nlohmann::ordered_json answerShape(const Query&) { return {{"kind", "choice"}, {"choices", {"A", "B", "equal"}}}; }

void validate(const QueryAnswer& a, const Query& q, const Mdp&, std::string_view where) {
  if (a.kind != Kind::Choice)
    throwInvalid("{} ({}): a comparison query takes \"choice\": \"A\", \"B\" or \"equal\"", where, q.id);
}

std::vector<Vector> rows(const QueryAnswer& answer, const Query& query, const AnswerContext& context) {
  const Vector phiA = discountedFeatureCount(context.mdp, query.trajectories[0].trajectory);
  const Vector phiB = discountedFeatureCount(context.mdp, query.trajectories[1].trajectory);
  std::vector<Vector> out;
  if (answer.choice == ComparisonChoice::A) {
    addPreferenceRow(out, phiA, phiB);
  } else if (answer.choice == ComparisonChoice::B) {
    addPreferenceRow(out, phiB, phiA);
  } else if (context.settings.equalAnswers == EqualAnswers::Pair) {
    addPreferenceRow(out, phiA, phiB);
    addPreferenceRow(out, phiB, phiA);
  }
  return out;
}

std::vector<AnswerOption> options(const Query& q, const AnswerContext& context) {
  std::vector<AnswerOption> out;
  QueryAnswer a;
  a.id = q.id;
  a.kind = Kind::Choice;
  for (const ComparisonChoice c : {ComparisonChoice::A, ComparisonChoice::B}) {
    a.choice = c;
    const Trajectory& t = q.trajectories[c == ComparisonChoice::A ? 0 : 1].trajectory;
    out.push_back({a, discountedFeatureCount(context.mdp, t), rows(a, q, context)});
  }
  return out;
}

QueryAnswer simulate(const Query& q, const RespondentInput& in, Rng& rng) {
  const auto ret = [&](const Trajectory& t) { return in.trueReward.dot(discountedFeatureCount(in.mdp, t)); };
  const double g = ret(q.trajectories[0].trajectory) - ret(q.trajectories[1].trajectory);
  const BinaryDecision d = decideBinary(in.teacher, g, g, rng);
  QueryAnswer a;
  a.id = q.id;
  a.kind = Kind::Choice;
  a.choice = d.answer == BinaryAnswer::First    ? ComparisonChoice::A
             : d.answer == BinaryAnswer::Second ? ComparisonChoice::B
                                                : ComparisonChoice::Equal;
  return a;
}

}  // namespace comparison_question

template <>
const QuestionDescriptor& questionDescriptorOf<ComparisonAtom>() {
  static const QuestionDescriptor descriptor{
      .modality = Modality::Comparison,
      .prompt = "Which is better?",
      .title = "Comparison",
      .instructions = "Two paths of the robot, A and B. Which is better? \"Equally good\" if they are worth the same; "
                      "\"Skip\" if you cannot tell.",
      .answerKind = "choice",
      .askedAtState = false,
      .minTrajectories = 2,
      .maxTrajectories = 2,
      .letteredTrajectories = true,
      .maxLength = false,
      .drafts = &comparison_question::drafts,
      .answerShape = &comparison_question::answerShape,
      .validate = &comparison_question::validate,
      .rows = &comparison_question::rows,
      .demonstrated = nullptr,
      .options = &comparison_question::options,
      .simulate = &comparison_question::simulate,
  };
  return descriptor;
}

}  // namespace hscot
