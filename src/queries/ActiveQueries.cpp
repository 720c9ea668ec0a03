// Asking the next questions (include/hscot/queries/ActiveQueries.hpp): answer options, the strategy registry, the
// step from a pool's state to its next batch.

#include "hscot/queries/ActiveQueries.hpp"

#include "hscot/core/AtomicFile.hpp"
#include "hscot/core/Error.hpp"
#include "hscot/core/InputFile.hpp"
#include "hscot/env/SolvedFamily.hpp"
#include "hscot/learning/LearnerRegistry.hpp"
#include "hscot/lp/LpBackends.hpp"
#include "hscot/queries/AnswerRows.hpp"
#include "hscot/queries/QueryExport.hpp"
#include "hscot/queries/QueryJson.hpp"
#include "hscot/queries/QuestionDescriptor.hpp"
#include "hscot/queries/SimulatedRespondent.hpp"

#include <algorithm>
#include <array>
#include <set>

namespace hscot {
namespace {

const std::array<QueryStrategyEntry, 5>& strategies() {
  static const std::array<QueryStrategyEntry, 5> kStrategies{detail::randomQueries(), detail::volumeRemovalQueries(),
                                                             detail::maxMinQueries(), detail::hscotEstimateQueries(),
                                                             detail::verifyQueries()};
  return kStrategies;
}

/// The options of one query (its question's); `solved` is its environment solved for ŵ, or null while ŵ = 0.
std::vector<AnswerOption> queryOptions(const Query& q, const QuerySet& set, const SolvedEnvironment* solved) {
  return questionDescriptor(q.modality).options(q, {set.environmentOf(q).mdp, set.settings, solved});
}

}  // namespace

std::span<const QueryStrategyEntry> queryStrategyRegistry() { return strategies(); }

const QueryStrategyEntry& queryStrategyNamed(std::string_view name) {
  for (const QueryStrategyEntry& s : strategies())
    if (s.name == name) return s;
  throwInvalid("unknown query strategy \"{}\" (known: {})", name, queryStrategyNames());
}

std::string queryStrategyNames() {
  std::string out;
  for (const QueryStrategyEntry& s : strategies()) out += (out.empty() ? "" : ", ") + std::string(s.name);
  return out;
}

std::size_t rationalOption(const std::vector<AnswerOption>& options, const Vector& w) {
  std::size_t best = 0;
  for (std::size_t o = 1; o < options.size(); ++o)
    if (w.dot(options[o].value) > w.dot(options[best].value)) best = o;
  return best;
}

std::vector<std::size_t> randomUnanswered(const ActiveState& state, std::size_t count,
                                          const std::vector<std::size_t>& taken) {
  std::vector<std::size_t> open;
  for (std::size_t i = 0; i < state.answered.size(); ++i)
    if (!state.answered[i] && std::find(taken.begin(), taken.end(), i) == taken.end()) open.push_back(i);
  std::vector<std::size_t> out;
  for (const std::size_t k : state.rng.sampleWithoutReplacement(open.size(), std::min(count, open.size())))
    out.push_back(open[k]);
  return out;
}

NextQueries nextQueries(const QuestionPool& pool, std::string_view strategy, std::size_t batch, std::uint64_t seed,
                        std::string_view learner) {
  const QueryStrategyEntry& entry = queryStrategyNamed(strategy);
  (void)learnerNamed(learner);
  if (batch < 1) throwInvalid("queries next: the batch must be at least 1 question");
  const QuerySet& set = pool.candidates;
  NextQueries out;
  out.poolSize = set.queries.size();
  out.answered = pool.answered.size();
  std::vector<char> answered(set.queries.size(), 0);
  for (const QueryAnswer& a : pool.answered)
    for (std::size_t i = 0; i < set.queries.size(); ++i)
      if (set.queries[i].id == a.id) answered[i] = 1;

  // What an informed strategy sees: the estimate, the answered rows, every open question's answer options.
  const int d = static_cast<int>(set.featureNames.size());
  Vector estimate = Vector::Zero(d);
  Matrix rows(0, d);
  std::vector<std::vector<AnswerOption>> options(set.queries.size());
  std::vector<std::size_t> rowAnswer, answerQuery;
  std::vector<Vector> withoutAnswer;
  for (const QueryAnswer& a : pool.answered) {
    std::size_t at = set.queries.size();
    for (std::size_t i = 0; i < set.queries.size() && at == set.queries.size(); ++i)
      if (set.queries[i].id == a.id) at = i;
    answerQuery.push_back(at);
  }
  if (entry.informed) {
    AnswerLearningOptions learning;
    learning.learner = std::string(learner);
    learning.demonstratorKnowsTruth = false;
    learning.volume = false;
    learning.seed = seed;
    const AnswerLearning current = learnFromAnswers(set, pool.answered, nullptr, learning);
    if (current.learned.weights.size() == d && current.learned.weights.allFinite()) estimate = current.learned.weights;
    std::size_t rowCount = 0;
    for (const LearnedAnswer& a : current.answers) rowCount += a.rows.size();
    rows.resize(static_cast<Eigen::Index>(rowCount), d);
    Eigen::Index r = 0;
    for (std::size_t k = 0; k < current.answers.size(); ++k)
      for (const Vector& v : current.answers[k].rows) {
        rows.row(r++) = v.transpose();
        rowAnswer.push_back(k);
      }
    // The single-answer dependence: ŵ relearnt without each answer in turn.
    if (entry.dependence && estimate.norm() > 0.0)
      for (std::size_t k = 0; k < pool.answered.size(); ++k) {
        std::vector<QueryAnswer> others = pool.answered;
        others.erase(others.begin() + static_cast<std::ptrdiff_t>(k));
        const Vector w = learnFromAnswers(set, others, nullptr, learning).learned.weights;
        withoutAnswer.push_back(w.size() == d && w.allFinite() ? w : Vector(Vector::Zero(d)));
      }
    std::vector<SolvedEnvironment> solved;
    if (estimate.norm() > 0.0) solved = solveQueryEnvironments(set.environments, estimate, 1);
    for (std::size_t i = 0; i < set.queries.size(); ++i)
      if (!answered[i])
        options[i] = queryOptions(set.queries[i], set,
                                  solved.empty() ? nullptr : &solved[set.environmentPosition(set.queries[i])]);
  }
  Rng rng = Rng(seed).child("next", {out.answered});
  const std::unique_ptr<LpSolver> solver = makeDefaultLpSolver();
  const ActiveState state{set, options, answered, rows, estimate, batch, rng, *solver, rowAnswer, answerQuery,
                          withoutAnswer};
  out.picked = !entry.informed || estimate.norm() > 0.0 ? entry.pick(state) : randomUnanswered(state, batch);

  out.batch = set;
  out.batch.queries.clear();
  std::set<int> environments;
  for (const std::size_t i : out.picked) {
    out.batch.queries.push_back(set.queries[i]);
    environments.insert(set.queries[i].environment);
  }
  out.batch.environments.clear();
  for (const QueryEnvironment& env : set.environments)
    if (environments.count(env.environment)) out.batch.environments.push_back(env);
  out.batch.source["strategy"] = std::string(strategy);
  if (learner != "max-margin") out.batch.source["learner"] = std::string(learner);
  out.batch.source["round_after_answers"] = out.answered;
  out.batch.exportId = queriesExportId(out.batch);
  return out;
}

NextQueries askNextQueries(const std::filesystem::path& folder, std::string_view strategy, std::size_t batch,
                           std::uint64_t seed, bool pictures, std::vector<std::string>* lines,
                           std::string_view learner) {
  if (!isPresent(folder / "candidates.json"))
    throwInvalid("queries next: {} is not a question pool (no candidates.json; make one with hscot queries export "
                 "... --method candidates)", folder.string());
  NextQueries next = nextQueries(readQuestionPool(folder), strategy, batch, seed, learner);
  // Every batch asked is kept (batches/<export id>.json), so answers to an earlier one can still be imported.
  writeFileAtomically(folder / "batches" / (next.batch.exportId + ".json"), queriesJson(next.batch).dump(1) + "\n");
  std::vector<std::string> written = writeQueryPage(next.batch, folder, {pictures});
  if (lines) *lines = std::move(written);
  return next;
}

}  // namespace hscot
