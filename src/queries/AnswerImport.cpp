// Learning from people's answers (include/hscot/queries/AnswerImport.hpp).

#include "hscot/queries/AnswerImport.hpp"

#include "hscot/core/AtomicFile.hpp"
#include "hscot/core/Cancellation.hpp"
#include "hscot/core/Error.hpp"
#include "hscot/core/InputFile.hpp"
#include "hscot/core/JsonInput.hpp"
#include "hscot/core/Rng.hpp"
#include "hscot/env/SolvedFamily.hpp"
#include "hscot/feedback/Atom.hpp"
#include "hscot/learning/LearnerRegistry.hpp"
#include "hscot/lp/LpBackends.hpp"
#include "hscot/mdp/Policy.hpp"
#include "hscot/mdp/SuccessorFeatures.hpp"
#include "hscot/queries/AnswerRows.hpp"
#include "hscot/queries/QuestionDescriptor.hpp"
#include "hscot/queries/QueryExport.hpp"
#include "hscot/queries/QueryJson.hpp"
#include "hscot/results/CellResultJson.hpp"
#include "hscot/results/ResultJson.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <numeric>
#include <set>
#include <thread>

namespace hscot {
namespace {

/// Whether the query's answers demonstrate (s, a) pairs, whose rows are ψ(s,a) − ψ(s,b) under the demonstrator's
/// policy (QuestionDescriptor::demonstrated).
bool demonstrates(const Query& query) { return questionDescriptor(query.modality).demonstrated != nullptr; }

/// ψ^{π_D} per environment, π_D the demonstrated policy: the demonstrated action at every state with an answer (the
/// last one given), fill[e][s] elsewhere, uniform over the actions while there is no fill.
std::vector<SuccessorFeatures> demonstratedSuccessorFeatures(const QuerySet& set,
                                                             const std::vector<const Query*>& queries,
                                                             const std::vector<QueryAnswer>& answers,
                                                             const std::vector<std::vector<ActionId>>& fill) {
  std::vector<Matrix> policies;
  for (std::size_t e = 0; e < set.environments.size(); ++e) {
    const Mdp& mdp = set.environments[e].mdp;
    Matrix p = Matrix::Constant(mdp.numStates(), mdp.numActions(), 1.0 / mdp.numActions());
    if (!fill.empty())
      for (StateId s = 0; s < mdp.numStates(); ++s) {
        p.row(s).setZero();
        p(s, fill[e][static_cast<std::size_t>(s)]) = 1.0;
      }
    policies.push_back(std::move(p));
  }
  for (std::size_t i = 0; i < answers.size(); ++i) {
    if (!demonstrates(*queries[i])) continue;
    Matrix& policy = policies[set.environmentPosition(*queries[i])];
    for (const auto& [s, a] : demonstratedPairs(answers[i], *queries[i])) {
      policy.row(s).setZero();
      policy(s, a) = 1.0;
    }
  }
  std::vector<SuccessorFeatures> out;
  for (std::size_t e = 0; e < set.environments.size(); ++e) {
    const Mdp& mdp = set.environments[e].mdp;
    for (const StateId t : mdp.terminals()) policies[e].row(t).setZero();
    out.push_back(computeSuccessorFeatures(mdp, Policy(mdp, std::move(policies[e]))));
  }
  return out;
}

/// ψ(s,a) − ψ(s,b) for every b ≠ a at each demonstrated (s, a) (zero rows dropped).
std::vector<Vector> demonstratedRows(const QueryAnswer& answer, const Query& query, const QuerySet& set,
                                     const SuccessorFeatures& psi) {
  const Mdp& mdp = set.environmentOf(query).mdp;
  std::vector<Vector> rows;
  for (const auto& [s, a] : demonstratedPairs(answer, query))
    for (ActionId b = 0; b < mdp.numActions(); ++b) {
      if (b == a) continue;
      if (!isCancellationOf(psi.at(s, a), psi.at(s, b))) rows.push_back((psi.at(s, a) - psi.at(s, b)).transpose());
    }
  return rows;
}

Matrix stack(const std::vector<LearnedAnswer>& answers, int d, std::vector<LearnerRowSource>* sources,
             const std::vector<std::size_t>* only = nullptr) {
  std::size_t n = 0;
  const auto included = [&](std::size_t i) {
    return !only || std::find(only->begin(), only->end(), i) != only->end();
  };
  for (std::size_t i = 0; i < answers.size(); ++i)
    if (included(i)) n += answers[i].rows.size();
  Matrix V(static_cast<Eigen::Index>(n), d);
  Eigen::Index r = 0;
  for (std::size_t i = 0; i < answers.size(); ++i) {
    if (!included(i)) continue;
    for (const Vector& v : answers[i].rows) {
      V.row(r++) = v.transpose();
      if (sources) sources->push_back({i, answers[i].modality});
    }
  }
  return V;
}

LearnerResult learnWith(const LearnerEntry& learner, const std::vector<LearnedAnswer>& answers, int d,
                        const AnswerLearningOptions& options, LpSolver& solver) {
  std::vector<LearnerRowSource> sources;
  const Matrix V = stack(answers, d, learner.atomRows ? &sources : nullptr);
  const std::uint64_t seed = Rng(options.seed).child("learner").nextU64();
  const unsigned threads = options.threads ? options.threads : std::max(1U, std::thread::hardware_concurrency());
  return learner.learn(LearnerInput{V, sources, seed, threads}, solver, options.learnerOptions);
}

bool sameAnswer(const QueryAnswer& a, const QueryAnswer& b) {
  if (a.kind != b.kind) return false;
  switch (a.kind) {
    case QueryAnswer::Kind::Action: return a.action == b.action;
    case QueryAnswer::Kind::Path: return *a.path == *b.path;
    case QueryAnswer::Kind::Choice: return a.choice == b.choice;
    case QueryAnswer::Kind::Stop: return a.stop == b.stop;
    case QueryAnswer::Kind::Order: return a.order == b.order;
    default: return true;
  }
}

/// Whether some w ≠ 0 satisfies every row of the answers in `subset`.
bool consistentSubset(const std::vector<LearnedAnswer>& answers, const std::vector<std::size_t>& subset, int d,
                      LpSolver& solver) {
  const Matrix V = stack(answers, d, nullptr, &subset);
  if (V.rows() == 0) return true;
  LearnerOptions plain;
  plain.uniqueOptimum = false;
  return learnReward(V, solver, plain).consistent();
}

/// G(D) to ±10% (95%): enough to tell a pinned answer set from a wide one, at a fraction of the analyses' cost.
ConeVolumeOptions answerVolumeOptions() {
  ConeVolumeOptions options;
  options.sampling.relativeTarget = 0.1;
  options.hitAndRun.relativeTarget = 0.1;
  options.hitAndRun.chains = 8;
  options.hitAndRun.initialSteps = 250;
  options.hitAndRun.maxSteps = 4'000;
  return options;
}

}  // namespace

AnswerLearning learnFromAnswers(const QuerySet& set, const std::vector<QueryAnswer>& answers,
                                const QueryDesign* design, const AnswerLearningOptions& options) {
  if (set.featureNames.empty()) throwInvalid("answers: the queries have no features");
  const int d = static_cast<int>(set.featureNames.size());
  AnswerLearning out;
  out.exportId = set.exportId;
  out.queries = set.queries.size();
  if (design && design->trueReward) out.trueReward = design->trueReward;
  const LearnerEntry& learner = learnerNamed(options.learner);
  const std::unique_ptr<LpSolver> solver = makeDefaultLpSolver();

  std::vector<const Query*> queries;
  bool demonstrations = false;
  for (const QueryAnswer& a : answers) {
    const Query* q = set.find(a.id);
    if (!q) throwInvalid("answers: unknown query id \"{}\"", a.id);
    queries.push_back(q);
    demonstrations = demonstrations || demonstrates(*q);
    out.answers.push_back({a, q->modality, {}, std::nullopt, std::nullopt});
  }
  // The rows of every answer but demonstrations, whose ψ depends on the demonstrator's policy (below).
  for (std::size_t i = 0; i < answers.size(); ++i)
    if (!demonstrates(*queries[i]))
      out.answers[i].rows = answerRows(answers[i], *queries[i], set, nullptr);
  if (demonstrations && options.demonstratorKnowsTruth && out.trueReward) {
    const std::vector<SolvedEnvironment> solved =
        solveQueryEnvironments(set.environments, *out.trueReward, options.threads);
    for (std::size_t i = 0; i < answers.size(); ++i)
      if (demonstrates(*queries[i]))
        out.answers[i].rows =
            answerRows(answers[i], *queries[i], set, &solved[set.environmentPosition(*queries[i])]);
  } else if (demonstrations) {
    // ψ of the demonstrated policy: the answers where given, the estimate's policy elsewhere (header comment).
    std::vector<std::vector<ActionId>> fill;  // per environment: the estimate's action per state (empty: uniform)
    for (int round = 0; round < kDemonstrationRounds; ++round) {
      const std::vector<SuccessorFeatures> psi = demonstratedSuccessorFeatures(set, queries, answers, fill);
      for (std::size_t i = 0; i < answers.size(); ++i)
        if (demonstrates(*queries[i]))
          out.answers[i].rows =
              demonstratedRows(answers[i], *queries[i], set, psi[set.environmentPosition(*queries[i])]);
      out.demonstrationRounds = round + 1;
      const LearnerResult estimate = learnWith(learner, out.answers, d, options, *solver);
      if (estimate.weights.size() != d || estimate.weights.norm() == 0.0 || !estimate.weights.allFinite()) break;
      std::vector<std::vector<ActionId>> next;
      for (const SolvedEnvironment& s : solveQueryEnvironments(set.environments, estimate.weights, options.threads)) {
        std::vector<ActionId> actions;
        for (const std::vector<ActionId>& best : s.optimal.optimalActions)
          actions.push_back(best.empty() ? 0 : best[0]);
        next.push_back(std::move(actions));
      }
      if (next == fill) break;
      fill = std::move(next);
    }
  }

  // Learn; on a contradiction name a minimal conflicting set and use the soft-margin learner.
  const Matrix V = stack(out.answers, d, nullptr);
  out.blindSpots = findBlindSpots(V, *solver, out.trueReward ? &*out.trueReward : nullptr, false);
  out.contradictory = V.rows() > 0 && out.blindSpots.onlyZero;
  const LearnerEntry* used = &learner;
  if (out.contradictory) {
    std::vector<std::size_t> kept;
    for (std::size_t i = 0; i < out.answers.size(); ++i) kept.push_back(i);
    for (std::size_t i = 0; i < out.answers.size(); ++i) {
      std::vector<std::size_t> without;
      for (const std::size_t k : kept)
        if (k != i) without.push_back(k);
      if (!consistentSubset(out.answers, without, d, *solver)) kept = std::move(without);
    }
    for (const std::size_t k : kept) out.conflict.push_back(out.answers[k].answer.id);
    if (learner.name != "soft-margin" && learner.name != "bayesian") used = &learnerNamed("soft-margin");
  }
  out.learner = std::string(used->name);
  out.learned = learnWith(*used, out.answers, d, options, *solver);
  if (!out.learned.weights.allFinite()) throwInvalid("answers: the learner returned a non-finite ŵ");
  if (options.volume) {
    Rng rng = Rng(options.seed).child("volume");
    out.volume = coneVolume(V, *solver, rng, answerVolumeOptions());
  }

  if (design) {
    for (const QueryAnswer& a : design->answers) {
      for (std::size_t i = 0; i < out.answers.size(); ++i)
        if (out.answers[i].answer.id == a.id) out.answers[i].agreesWithDesign = sameAnswer(out.answers[i].answer, a);
    }
  }
  if (out.trueReward) {
    for (LearnedAnswer& a : out.answers) a.consistentWithTruth = rowsConsistentWith(a.rows, *out.trueReward);
    const Vector w = out.learned.weights.size() == d ? out.learned.weights : Vector::Zero(d);
    const auto regrets = [&](const std::vector<QueryEnvironment>& environments) {
      const EnvironmentFamily family = queryFamily(environments, *out.trueReward);
      std::vector<int> indices(environments.size());
      std::iota(indices.begin(), indices.end(), 0);
      const std::vector<SolvedEnvironment> solved = solveFamily(family, options.threads);
      RegretSummary summary = evaluateRegrets(family, solved, indices, w, {}, options.threads);
      for (std::size_t i = 0; i < environments.size(); ++i) summary.environments[i] = environments[i].familyIndex;
      return summary;
    };
    out.queryRegret = regrets(set.environments);
    if (design && !design->heldOut.empty()) out.heldOutRegret = regrets(design->heldOut);
  }
  out.noise = respondentNoise(out);
  return out;
}

NoiseCalibration respondentNoise(const AnswerLearning& learning) {
  const bool known = learning.trueReward.has_value();
  const Vector& learned = learning.learned.weights;
  const double norm = learned.norm();
  std::vector<double> gains;
  if (known || norm > 0.0) {
    // β is in the units of the reward: w* as the simulated teacher uses it, ŵ at unit norm (the Bayesian learner's).
    const Vector w = known ? *learning.trueReward : Vector(learned / norm);
    // A choice of A or B (a comparison's answer) is one preference with its one row.
    for (const LearnedAnswer& a : learning.answers)
      if (a.answer.kind == QueryAnswer::Kind::Choice && a.answer.choice != ComparisonChoice::Equal &&
          a.rows.size() == 1 && a.rows.front().size() == w.size())
        gains.push_back(w.dot(a.rows.front()));
  }
  NoiseCalibration c = calibrateNoise(gains, known ? "true_reward" : "learned");
  if (!known && norm == 0.0) c.unavailable = "the learned reward is 0";
  return c;
}

nlohmann::ordered_json toJson(const AnswerLearning& learning) {
  using Json = nlohmann::ordered_json;
  Json out = queriesFileHeader(kLearnedFormat, learning.exportId);
  out["queries"] = learning.queries;
  out["answered"] = learning.answers.size();
  std::size_t rows = 0, agreeing = 0, withDesign = 0, consistent = 0;
  Json answers = Json::array();
  for (const LearnedAnswer& a : learning.answers) {
    Json j;
    j["id"] = a.answer.id;
    j["modality"] = toString(a.modality);
    j["answer"] = answerJson(a.answer);
    j["provenance"] = "answered";
    Json r = Json::array();
    for (const Vector& v : a.rows) r.push_back(vectorJson(v));
    j["rows"] = std::move(r);
    rows += a.rows.size();
    if (a.agreesWithDesign) {
      j["agrees_with_design"] = *a.agreesWithDesign;
      ++withDesign;
      agreeing += *a.agreesWithDesign ? 1 : 0;
    }
    if (a.consistentWithTruth) {
      j["consistent_with_truth"] = *a.consistentWithTruth;
      consistent += *a.consistentWithTruth ? 1 : 0;
    }
    answers.push_back(std::move(j));
  }
  out["rows"] = rows;
  out["learner_name"] = learning.learner;
  out["learner"] = learnerResultJson(learning.learned, rows);
  out["contradictory"] = learning.contradictory;
  out["conflicting_answers"] = learning.conflict;
  if (learning.volume) {
    Json g;
    g["value"] = learning.volume->value;
    g["lower"] = learning.volume->lower;
    g["upper"] = learning.volume->upper;
    g["status"] = toString(learning.volume->status);
    g["method"] = toString(learning.volume->method);
    out["cone_volume"] = std::move(g);
  }
  out["blind_spots"] = blindSpotSummaryJson(learning.blindSpots);
  out["demonstration_rounds"] = learning.demonstrationRounds;
  out["noise"] = toJson(learning.noise);
  Json truth;
  truth["known"] = learning.trueReward.has_value();
  if (learning.trueReward) {
    truth["true_reward"] = vectorJson(*learning.trueReward);
    truth["answers_with_design"] = withDesign;
    truth["agreeing_with_design"] = agreeing;
    truth["agreement"] = withDesign ? static_cast<double>(agreeing) / static_cast<double>(withDesign) : 0.0;
    truth["consistent_with_truth"] = consistent;
    const Vector& w = learning.learned.weights;
    const double norms = w.size() == learning.trueReward->size() ? w.norm() * learning.trueReward->norm() : 0.0;
    truth["cosine_similarity"] = norms > 0.0 ? Json(w.dot(*learning.trueReward) / norms) : Json();
  }
  if (learning.queryRegret) truth["train"] = regretJson(*learning.queryRegret);
  if (learning.heldOutRegret) truth["heldout"] = regretJson(*learning.heldOutRegret);
  out["truth"] = std::move(truth);
  out["answers"] = std::move(answers);
  return out;
}

QuestionPool readQuestionPool(const std::filesystem::path& folder) {
  QuestionPool pool{readQuerySet(folder / "candidates.json"), {}, std::nullopt};
  const std::filesystem::path answered = folder / "answered.json";
  if (isPresent(answered))
    pool.answered = answerSheetFromJson(parseJsonDocument(readTextFile(answered), answered.string()),
                                        answered.string(), pool.candidates).answers;
  const std::filesystem::path design = folder / "design.json";
  if (isPresent(design))
    pool.design = designFromJson(parseJsonDocument(readTextFile(design), design.string()), design.string(),
                                 pool.candidates);
  return pool;
}

AnswerLearning importAnswers(const std::filesystem::path& folder, const std::filesystem::path& answersFile,
                             const std::filesystem::path& out, const AnswerLearningOptions& options) {
  namespace fs = std::filesystem;
  (void)requireInputFile(answersFile);  // a FIFO, a device or a huge file is refused before any work
  if (!isPresent(folder / "queries.json"))
    throwInvalid("answers import: {} has no queries.json (export queries first: hscot queries export)",
                 folder.string());
  const QuerySet shown = readQuerySet(folder / "queries.json");
  const AnswerSheet sheet =
      answerSheetFromJson(parseJsonDocument(readTextFile(answersFile), answersFile.string()), answersFile.string(),
                          shown);
  if (isPresent(folder / "candidates.json")) {
    QuestionPool pool = readQuestionPool(folder);
    std::set<std::string> before;
    for (const QueryAnswer& a : pool.answered) before.insert(a.id);
    for (const QueryAnswer& a : sheet.answers) {
      if (before.count(a.id))
        throwInvalid("{}: query \"{}\" was answered in an earlier round (answered.json)", answersFile.string(), a.id);
      const Query* q = pool.candidates.find(a.id);
      if (!q || !(*q == *shown.find(a.id)))
        throwInvalid("{}: query \"{}\" is not the pool's query of that id", answersFile.string(), a.id);
      pool.answered.push_back(a);
    }
    AnswerLearningOptions pooled = options;
    pooled.demonstratorKnowsTruth = false;
    const AnswerLearning learning =
        learnFromAnswers(pool.candidates, pool.answered, pool.design ? &*pool.design : nullptr, pooled);
    const AnswerSheet merged{pool.candidates.exportId, sheet.respondent, pool.answered};
    writeFilesAtomically({{folder / "answered.json", answerSheetJson(merged).dump(1) + "\n"},
                          {out, toJson(learning).dump(1) + "\n"}});
    return learning;
  }
  std::optional<QueryDesign> design;
  if (isPresent(folder / "design.json")) {
    const fs::path file = folder / "design.json";
    design = designFromJson(parseJsonDocument(readTextFile(file), file.string()), file.string(), shown);
  }
  const AnswerLearning learning = learnFromAnswers(shown, sheet.answers, design ? &*design : nullptr, options);
  writeFileAtomically(out, toJson(learning).dump(1) + "\n");
  return learning;
}

}  // namespace hscot
