#pragma once
// The question descriptor: everything the queries stage knows about one modality's question, in one place. The
// exporter, the files, the answering page, answer import, the active strategies and the simulated respondents read
// a modality's descriptor and never test the modality themselves.
//
// A modality's question is its own file (src/queries/<Name>Question.cpp, defining questionDescriptorOf<Payload>(),
// the payload being the modality's alternative of AtomPayload); the table (questionDescriptor below) is built from
// AtomPayload's alternatives, so a modality without its question does not link. Per descriptor:
//   prompt, title, instructions  what the page shows: the question, the page header, one line of how to answer
//   answerKind       the answer's shape on the page and in queries.json ("action-or-path", "choice", "stop", "path",
//                    "order"): the page draws a widget per kind, not per modality
//   askedAtState     the query names a state (queries.json "state"), asked about with the environment's actions
//   trajectories     how many trajectories the query shows, and their labels (lettered "A", "B", … or "rollout")
//   maxLength        the answer's paths are bounded by answer.max_length
//   drafts           the queries of one candidate atom with their designed answers: answered as designed, each gives
//                    back exactly rows of the atom (every row once over the atom's queries)
//   answerShape      queries.json's "answer" object of a query
//   validate         an answer's kind and range against its query (throws "<where> (<id>): <problem>")
//   rows             the rows v (w·v ≥ 0) an answer means, built as the teacher's atom of the modality builds them
//   demonstrated     the (s, a) pairs an answer demonstrates, for modalities whose rows are ψ(s,a) − ψ(s,b) under
//                    the demonstrator's policy (null otherwise: rows need no demonstrator)
//   options          the finite answer options of an unanswered query, with the features a respondent compares
//                    and the rows each adds (queries/ActiveQueries.hpp)
//   simulate         a simulated respondent's answer under w* and a teacher model (queries/SimulatedRespondent.hpp)

#include "hscot/core/Rng.hpp"
#include "hscot/core/Types.hpp"
#include "hscot/env/SolvedFamily.hpp"
#include "hscot/feedback/Atom.hpp"
#include "hscot/feedback/TeacherModel.hpp"
#include "hscot/feedback/TrajectoryPool.hpp"
#include "hscot/queries/Query.hpp"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace hscot {

/// A query with the answer its designer expects (the teacher's, for an exported teaching set).
struct QuestionDraft {
  Query query;
  QueryAnswer designed;
};

/// What a draft is made from: one candidate atom of one training environment.
struct DraftInput {
  const Atom& atom;
  const TrajectoryPool& pool;  ///< the environment's pool (the atom's indices refer to it)
  int environment = 0;         ///< the query's environment (the training-environment index)
  int maxLength = 0;           ///< the cell's pool horizon (max_horizon, or segment_length when set): the default
                               ///< bound of answer paths
  Rng& order;                  ///< for the order in which the query shows its trajectories
};

/// What a rows function sees besides the answer and its query.
struct AnswerContext {
  const Mdp& mdp;                          ///< the query's environment
  const QueryRowSettings& settings;        ///< the source cell's halt semantics, "can't tell" rows, tie rows
  const SolvedEnvironment* solved;         ///< the demonstrator's solved environment (null: none known)
};

/// One answer a respondent could give to an open query (queries/ActiveQueries.hpp).
struct AnswerOption {
  QueryAnswer answer;
  Vector value;               ///< the features a respondent with reward w compares: rational = argmax_o w·value_o
  std::vector<Vector> rows;   ///< the rows the answer would add
};

/// What a simulated respondent knows.
struct RespondentInput {
  const Mdp& mdp;
  const SolvedEnvironment& solved;  ///< the environment solved for w*
  const Vector& trueReward;         ///< w*
  const TeacherModel& teacher;      ///< rational, boltzmann:β or mistake:p
  const QueryRowSettings& settings;
};

struct QuestionDescriptor {
  Modality modality = Modality::Demonstration;
  std::string_view prompt;
  std::string_view title;
  std::string_view instructions;
  std::string_view answerKind;
  bool askedAtState = false;
  std::size_t minTrajectories = 0;
  std::size_t maxTrajectories = 0;
  bool letteredTrajectories = false;  ///< labels "A", "B", …; otherwise every trajectory is the "rollout"
  bool maxLength = false;
  std::vector<QuestionDraft> (*drafts)(const DraftInput& input) = nullptr;
  nlohmann::ordered_json (*answerShape)(const Query& query) = nullptr;
  void (*validate)(const QueryAnswer& answer, const Query& query, const Mdp& mdp, std::string_view where) = nullptr;
  std::vector<Vector> (*rows)(const QueryAnswer& answer, const Query& query, const AnswerContext& context) = nullptr;
  std::vector<std::pair<StateId, ActionId>> (*demonstrated)(const QueryAnswer& answer, const Query& query) = nullptr;
  std::vector<AnswerOption> (*options)(const Query& query, const AnswerContext& context) = nullptr;
  QueryAnswer (*simulate)(const Query& query, const RespondentInput& input, Rng& rng) = nullptr;
};

/// The question of the modality whose payload is `Payload` (defined in src/queries/<Name>Question.cpp).
template <typename Payload>
[[nodiscard]] const QuestionDescriptor& questionDescriptorOf();

/// The question of `modality`.
[[nodiscard]] const QuestionDescriptor& questionDescriptor(Modality modality);

/// The labels of `count` trajectories of a query of `modality`; throws std::invalid_argument when the modality's
/// queries do not show that many.
[[nodiscard]] std::vector<std::string> trajectoryLabels(Modality modality, std::size_t count);

/// Every question, keyed by modality name: {"label", "title", "instructions", "answer"}. The answering page reads it.
[[nodiscard]] nlohmann::ordered_json questionKindsJson();

/// A query of `modality` without trajectories or state, in environment `environment`, with its prompt.
[[nodiscard]] Query emptyQuery(Modality modality, int environment);

/// Φ(τ) − Φ(τ') of the query's environment, or nothing when it is rounding noise (core/Cancellation.hpp).
void addPreferenceRow(std::vector<Vector>& rows, const Vector& preferred, const Vector& other);

}  // namespace hscot
