// The demonstration question (queries/QuestionDescriptor.hpp): "What would you do here?" at a state s.
//
//   shows    the state s of one demonstrated pair of the atom (one query per pair), no trajectory
//   answer   an action a, or a path of 1..max_length steps from s
//   rows     ψ(s,a) − ψ(s,b) for every b not tied with a (feedback/Demonstration.hpp), at (s, a) or at every distinct
//            (s_t, a_t) of the path, ψ of the demonstrator's policy (the caller's solved environment)
//   options  every action a with value ψ(s,a) of the estimate's optimal policy (one-step features E[φ(s')|s,a] while
//            no estimate is known, with the one-step rows of queries/AnswerRows.hpp)
//   respond  rational: an optimal action, uniform among the tied; boltzmann:β: a ~ softmax(β Q*(s,·)); mistake:p:
//            the rational action, replaced with probability p by another one, uniformly

#include "hscot/core/Error.hpp"
#include "hscot/feedback/Demonstration.hpp"
#include "hscot/queries/AnswerRows.hpp"
#include "hscot/queries/QuestionDescriptor.hpp"

#include <cmath>
#include <set>

namespace hscot {
namespace demonstration_question {

using Kind = QueryAnswer::Kind;

std::vector<QuestionDraft> drafts(const DraftInput& in) {
  const auto& payload = std::get<DemonstrationAtom>(in.atom.payload);
  std::vector<QuestionDraft> out;
  for (std::size_t k = 0; k < payload.states.size(); ++k) {
    QuestionDraft draft{emptyQuery(Modality::Demonstration, in.environment), {}};
    draft.query.state = payload.states[k];
    draft.query.maxLength = in.maxLength;
    draft.designed.kind = Kind::Action;
    draft.designed.action = payload.actions[k];
    out.push_back(std::move(draft));
  }
  return out;
}

nlohmann::ordered_json answerShape(const Query& q) { return {{"kind", "action-or-path"}, {"max_length", q.maxLength}}; }

void validate(const QueryAnswer& a, const Query& q, const Mdp& mdp, std::string_view where) {
  if (a.kind == Kind::Action) {
    if (a.action < 0 || a.action >= mdp.numActions())
      throwInvalid("{} ({}): action {} is not an action of the environment (0..{})", where, q.id, a.action,
                   mdp.numActions() - 1);
  } else if (a.kind == Kind::Path) {
    if (a.path->start() != q.state)
      throwInvalid("{} ({}): the path starts at state {}, the query asks about state {}", where, q.id,
                   a.path->start(), q.state);
  } else {
    throwInvalid("{} ({}): a demonstration query takes \"action\" or \"path\"", where, q.id);
  }
}

std::vector<std::pair<StateId, ActionId>> demonstrated(const QueryAnswer& answer, const Query& query) {
  std::vector<std::pair<StateId, ActionId>> pairs;
  if (answer.kind == Kind::Action) {
    pairs.emplace_back(query.state, answer.action);
    return pairs;
  }
  std::set<std::pair<StateId, ActionId>> seen;
  for (int t = 0; t < answer.path->length(); ++t) {
    const std::pair pair{answer.path->states()[static_cast<std::size_t>(t)],
                         answer.path->actions()[static_cast<std::size_t>(t)]};
    if (seen.insert(pair).second) pairs.push_back(pair);
  }
  return pairs;
}

std::vector<Vector> rows(const QueryAnswer& answer, const Query& query, const AnswerContext& context) {
  if (!context.solved)
    throwInvalid("answer {}: demonstration rows need the demonstrator's solved environment", query.id);
  std::vector<Vector> out;
  for (const auto& [s, a] : demonstrated(answer, query))
    for (Vector& v : demonstrationRows(context.mdp, *context.solved, s, a, context.settings.demoTieRows))
      out.push_back(std::move(v));  // demonstrationRows drops rounding noise itself
  return out;
}

std::vector<AnswerOption> options(const Query& q, const AnswerContext& context) {
  const Mdp& mdp = context.mdp;
  std::vector<AnswerOption> out;
  QueryAnswer a;
  a.id = q.id;
  a.kind = Kind::Action;
  for (ActionId b = 0; b < mdp.numActions(); ++b) {
    a.action = b;
    Vector value = Vector::Zero(mdp.featureDim());
    if (context.solved) {
      value = context.solved->successorFeatures.at(q.state, b).transpose();
    } else {
      for (const Transition& t : mdp.transitions(q.state, b))
        value += t.probability * mdp.features().row(t.next).transpose();
    }
    out.push_back({a, value, context.solved ? rows(a, q, context) : oneStepDemonstrationRows(mdp, q.state, b)});
  }
  return out;
}

QueryAnswer simulate(const Query& q, const RespondentInput& in, Rng& rng) {
  const Mdp& mdp = in.mdp;
  const std::vector<ActionId>& best = in.solved.optimal.optimalActions[static_cast<std::size_t>(q.state)];
  QueryAnswer a;
  a.id = q.id;
  a.kind = Kind::Action;
  if (in.teacher.kind == TeacherModelKind::Boltzmann) {
    const auto qs = in.solved.optimal.q.row(q.state);
    std::vector<double> weights(static_cast<std::size_t>(mdp.numActions()));
    for (ActionId b = 0; b < mdp.numActions(); ++b)
      weights[static_cast<std::size_t>(b)] = std::exp(in.teacher.beta() * (qs(b) - qs.maxCoeff()));
    a.action = static_cast<ActionId>(rng.categorical(weights));
  } else {
    a.action = best[static_cast<std::size_t>(rng.below(best.size()))];
    if (mistakeStrikes(in.teacher, rng) && mdp.numActions() > 1) {
      const auto other = static_cast<ActionId>(rng.below(static_cast<std::uint64_t>(mdp.numActions() - 1)));
      a.action = other >= a.action ? other + 1 : other;
    }
  }
  return a;
}

}  // namespace demonstration_question

template <>
const QuestionDescriptor& questionDescriptorOf<DemonstrationAtom>() {
  static const QuestionDescriptor descriptor{
      .modality = Modality::Demonstration,
      .prompt = "What would you do here?",
      .title = "What would you do",
      .instructions = "Show what the robot should do from where it is: choose one action, or \"Walk a path\" to show "
                      "several steps.",
      .answerKind = "action-or-path",
      .askedAtState = true,
      .minTrajectories = 0,
      .maxTrajectories = 0,
      .maxLength = true,
      .drafts = &demonstration_question::drafts,
      .answerShape = &demonstration_question::answerShape,
      .validate = &demonstration_question::validate,
      .rows = &demonstration_question::rows,
      .demonstrated = &demonstration_question::demonstrated,
      .options = &demonstration_question::options,
      .simulate = &demonstration_question::simulate,
  };
  return descriptor;
}

}  // namespace hscot
