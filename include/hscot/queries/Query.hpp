#pragma once
// Queries for people (docs/queries.md): a question shown to a respondent, the answer they give, and the folder of
// questions an export writes.
//
// A query asks, in one training environment of a cell, its modality's question (queries/QuestionDescriptor.hpp and
// src/queries/<Name>Question.cpp define each: what it shows, the answers it takes and the rows they mean). Every
// answer turns into rows v (w·v ≥ 0) exactly as the teacher's atom of the same modality does, so the designed answers
// of an exported teaching set give back its rows.

#include "hscot/core/Types.hpp"
#include "hscot/env/EnvironmentFamily.hpp"
#include "hscot/env/SolvedFamily.hpp"
#include "hscot/feedback/FeedbackSettings.hpp"
#include "hscot/feedback/Modality.hpp"
#include "hscot/feedback/Trajectory.hpp"
#include "hscot/mdp/Mdp.hpp"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

namespace hscot {

/// The queries file's format name and version (queries.json), and those of the answers and design files.
inline constexpr std::string_view kQueriesFormat = "hscot-queries";
inline constexpr std::string_view kAnswersFormat = "hscot-answers";
inline constexpr std::string_view kDesignFormat = "hscot-queries-design";
inline constexpr std::string_view kLearnedFormat = "hscot-learned";
inline constexpr int kQueriesVersion = 1;

/// The choices of a comparison, in their file spelling.
enum class ComparisonChoice { A, B, Equal };

struct LabelledTrajectory {
  std::string label;  ///< "A", "B" (comparisons) or "rollout"
  Trajectory trajectory;
  bool operator==(const LabelledTrajectory&) const = default;
};

struct Query {
  std::string id;  ///< unique in its file: letters, digits, '-' and '_'
  Modality modality = Modality::Comparison;
  int environment = 0;  ///< index into QuerySet::environments' `environment` values (a training environment)
  std::string prompt;   ///< what the page asks (the question's prompt unless the file says otherwise)
  StateId state = -1;   ///< questions asked at a state (QuestionDescriptor::askedAtState): that state
  std::vector<LabelledTrajectory> trajectories;  ///< what it shows: lettered "A", "B", … or one "rollout"
  int maxLength = 0;  ///< questions answered with a path (QuestionDescriptor::maxLength): the longest accepted
  bool operator==(const Query&) const = default;
};

/// One environment the queries are asked in.
struct QueryEnvironment {
  int environment = 0;  ///< the index queries refer to (the source cell's training-environment index)
  int familyIndex = 0;  ///< its index in the family
  Mdp mdp;              ///< must have state labels (x, y) to be drawn
};

/// How answers turn into rows: the settings of the cell the queries came from.
struct QueryRowSettings {
  EStopHalt estopHalt = EStopHalt::Stay;
  EqualAnswers equalAnswers = EqualAnswers::Pair;
  bool demoTieRows = false;
};

/// What the answering page tells a respondent before the first question, and whether it shuffles the questions
/// (from the cell config's [study]: config/CellConfig.hpp StudySettings). Shown as text, never as HTML.
struct QueryStudy {
  std::string instructions;
  std::string consent;
  bool shuffle = true;
  bool operator==(const QueryStudy&) const = default;
};

/// The contents of queries.json (docs/queries.md).
struct QuerySet {
  std::string exportId;  ///< 16 hex digits: FNV-1a of the file's other contents (queriesJson computes it)
  std::string title;
  nlohmann::ordered_json source = nlohmann::ordered_json::object();  ///< where the queries came from
  nlohmann::ordered_json family;  ///< the family record ({"name", "kind", "seed", "parameters"}) or null
  QueryRowSettings settings;
  std::vector<std::string> featureNames;
  std::vector<QueryEnvironment> environments;
  std::vector<Query> queries;
  std::optional<QueryStudy> study{};  ///< the study's texts, when the cell config has a [study]

  /// The environment a query refers to, and its position in `environments`; throw std::invalid_argument when there
  /// is none.
  [[nodiscard]] const QueryEnvironment& environmentOf(const Query& query) const;
  [[nodiscard]] std::size_t environmentPosition(const Query& query) const;
  /// The query with this id, or nullptr.
  [[nodiscard]] const Query* find(std::string_view id) const;
};

/// The query environments as a family sharing the reward `w` (any d-vector: w*, or an estimate ŵ), and that family
/// solved (one SolvedEnvironment per entry of `environments`, in order; threads = 0 uses every core).
[[nodiscard]] EnvironmentFamily queryFamily(const std::vector<QueryEnvironment>& environments, const Vector& w);
[[nodiscard]] std::vector<SolvedEnvironment> solveQueryEnvironments(const std::vector<QueryEnvironment>& environments,
                                                                    const Vector& w, unsigned threads);

/// An answer, as an answers file holds it: one of the answer vocabulary's kinds (which a query takes, its question
/// says).
struct QueryAnswer {
  /// Skip: the respondent could not tell or did not want to answer (an abstention: no rows, any question).
  enum class Kind { Action, Path, Choice, Stop, Never, Keep, Order, Skip };
  std::string id;
  Kind kind = Kind::Choice;
  ActionId action = 0;               ///< Kind::Action
  std::optional<Trajectory> path;    ///< Kind::Path
  ComparisonChoice choice = ComparisonChoice::A;  ///< Kind::Choice
  int stop = 0;                      ///< Kind::Stop
  std::vector<int> order;            ///< Kind::Order: the query's trajectory positions, best first, each once
  std::optional<double> seconds;     ///< the time the respondent took, when recorded
  bool operator==(const QueryAnswer&) const = default;
};

/// The contents of answers.json.
struct AnswerSheet {
  std::string exportId;
  std::string respondent;  ///< free text, may be empty
  std::vector<QueryAnswer> answers;
  /// The order the page showed the questions in (query ids) and the seed it was drawn from, when it shuffled them.
  std::vector<std::string> shownOrder{};
  std::optional<std::uint64_t> orderSeed{};
};

/// What the designer of the queries knows (design.json): the true reward when there is one, the designed answer of
/// every query (the simulated teacher's, for an exported teaching set) and the held-out environments regret is
/// measured on.
struct QueryDesign {
  std::string exportId;
  std::optional<Vector> trueReward;
  std::vector<QueryAnswer> answers;  ///< the designed answers, in query order (a query may have none)
  std::vector<QueryEnvironment> heldOut;
  std::string method;  ///< the teacher whose teaching set was exported ("candidates": every candidate)
  std::size_t teachingSetAtoms = 0;  ///< |D| of that teacher (0 for "candidates")
  /// The attention checks among the queries (ids): comparisons outside the teaching set whose designed answer every
  /// reward consistent with all candidates gives (queries/AttentionChecks.hpp).
  std::vector<std::string> attentionChecks{};
};

}  // namespace hscot
