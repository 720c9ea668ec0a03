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
#include <cctype>
#include <cmath>
#include <map>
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
             const std::vector<std::size_t>* only = nullptr, const std::vector<double>* scales = nullptr) {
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
    const double scale = scales && !scales->empty() ? (*scales)[i] : 1.0;
    for (const Vector& v : answers[i].rows) {
      V.row(r++) = scale * v.transpose();
      if (sources) sources->push_back({i, answers[i].modality});
    }
  }
  return V;
}

LearnerResult learnWith(const LearnerEntry& learner, const std::vector<LearnedAnswer>& answers, int d,
                        const AnswerLearningOptions& options, LpSolver& solver) {
  std::vector<LearnerRowSource> sources;
  const Matrix V = stack(answers, d, learner.atomRows ? &sources : nullptr, nullptr, &options.answerScales);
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
  if (!options.answerScales.empty() && options.answerScales.size() != answers.size())
    throwInvalid("answers: {} row scales for {} answers", options.answerScales.size(), answers.size());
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
    out.answers.push_back({a, q->modality, {}, std::nullopt, std::nullopt, {}});
  }
  // Attention checks are scored, not learnt from (LearnedAnswer::attentionCheck).
  if (design)
    for (LearnedAnswer& a : out.answers)
      a.attentionCheck = std::find(design->attentionChecks.begin(), design->attentionChecks.end(), a.answer.id) !=
                         design->attentionChecks.end();
  // The rows of every answer but demonstrations, whose ψ depends on the demonstrator's policy (below).
  for (std::size_t i = 0; i < answers.size(); ++i)
    if (!demonstrates(*queries[i]) && !out.answers[i].attentionCheck)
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
    out.conflictAnswers = kept;
    if (learner.name != "soft-margin" && learner.name != "bayesian" && learner.name != "robust-em")
      used = &learnerNamed("soft-margin");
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
        if (out.answers[i].answer.id == a.id && !isAbstention(out.answers[i].answer))
          out.answers[i].agreesWithDesign = sameAnswer(out.answers[i].answer, a);
    }
  }
  for (const LearnedAnswer& a : out.answers) {
    out.skipped += isAbstention(a.answer) ? 1 : 0;
    if (a.attentionCheck && a.agreesWithDesign) {
      ++out.attentionChecks;
      out.attentionPassed += *a.agreesWithDesign ? 1 : 0;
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

DesignAgreement designAgreement(const AnswerLearning& learning) {
  DesignAgreement out;
  for (const LearnedAnswer& a : learning.answers)
    if (a.agreesWithDesign) {  // never set for a skip
      ++out.answers;
      out.agreeing += *a.agreesWithDesign ? 1 : 0;
    }
  return out;
}

nlohmann::ordered_json toJson(const AnswerLearning& learning) {
  using Json = nlohmann::ordered_json;
  Json out = queriesFileHeader(kLearnedFormat, learning.exportId);
  out["queries"] = learning.queries;
  out["answered"] = learning.answers.size();
  std::size_t rows = 0, consistent = 0;
  Json answers = Json::array();
  // The robust-EM learner's posterior that each answer is a mistake (its atoms are the answers' positions).
  const auto robustPosterior = [&](std::size_t i) -> std::optional<double> {
    if (!learning.learned.robust) return std::nullopt;
    const RobustSummary& r = *learning.learned.robust;
    for (std::size_t k = 0; k < r.atoms.size(); ++k)
      if (r.atoms[k] == i) return r.mistakePosterior[k];
    return std::nullopt;
  };
  Json distrusted = Json::array();
  for (std::size_t i = 0; i < learning.answers.size(); ++i) {
    const LearnedAnswer& a = learning.answers[i];
    Json j;
    j["id"] = a.answer.id;
    j["modality"] = toString(a.modality);
    j["answer"] = answerJson(a.answer);
    j["provenance"] = "answered";
    if (a.attentionCheck) j["attention_check"] = true;
    if (!a.respondent.empty()) j["respondent"] = a.respondent;
    Json r = Json::array();
    for (const Vector& v : a.rows) r.push_back(vectorJson(v));
    j["rows"] = std::move(r);
    rows += a.rows.size();
    if (a.agreesWithDesign) j["agrees_with_design"] = *a.agreesWithDesign;
    if (a.consistentWithTruth) {
      j["consistent_with_truth"] = *a.consistentWithTruth;
      consistent += *a.consistentWithTruth ? 1 : 0;
    }
    if (const std::optional<double> rho = robustPosterior(i)) {
      j["mistake_posterior"] = *rho;
      const std::vector<std::size_t>& left = learning.learned.robust->distrusted;
      const bool leftOut = std::find(left.begin(), left.end(), i) != left.end();
      j["distrusted"] = leftOut;
      if (leftOut) distrusted.push_back(a.answer.id);
    }
    answers.push_back(std::move(j));
  }
  out["rows"] = rows;
  out["skipped"] = learning.skipped;
  out["attention_checks"] = {{"answered", learning.attentionChecks}, {"passed", learning.attentionPassed}};
  out["learner_name"] = learning.learner;
  out["learner"] = learnerResultJson(learning.learned, rows);
  out["contradictory"] = learning.contradictory;
  out["conflicting_answers"] = learning.conflict;
  if (learning.learned.robust) out["distrusted_answers"] = std::move(distrusted);
  if (std::any_of(learning.answers.begin(), learning.answers.end(),
                  [](const LearnedAnswer& a) { return !a.respondent.empty(); })) {
    Json whose = Json::array();
    for (const std::size_t k : learning.conflictAnswers) whose.push_back(learning.answers[k].respondent);
    out["conflicting_respondents"] = std::move(whose);
  }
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
    const DesignAgreement agreement = designAgreement(learning);
    truth["answers_with_design"] = agreement.answers;
    truth["agreeing_with_design"] = agreement.agreeing;
    truth["agreement"] = agreement.answers
                             ? static_cast<double>(agreement.agreeing) / static_cast<double>(agreement.answers)
                             : 0.0;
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

AnswerPooling parseAnswerPooling(std::string_view name) {
  if (name == "all") return AnswerPooling::All;
  if (name == "majority") return AnswerPooling::Majority;
  if (name == "noise-weighted") return AnswerPooling::NoiseWeighted;
  throwInvalid("unknown pooling \"{}\" (known: all, majority, noise-weighted)", name);
}

std::string_view toString(AnswerPooling pooling) {
  switch (pooling) {
    case AnswerPooling::All: return "all";
    case AnswerPooling::Majority: return "majority";
    case AnswerPooling::NoiseWeighted: return "noise-weighted";
  }
  return "all";
}

namespace respondents_detail {

std::string respondentName(const AnswerSheet& sheet, std::size_t position) {
  return sheet.respondent.empty() ? fmt::format("respondent {}", position + 1) : sheet.respondent;
}

/// β_r/β of the noise-weighted pooling (AnswerPooling): min(β_r, β)/β, β_r the respondent's β for a unit reward.
double betaScale(const AnswerLearning& alone, const LearnerOptions& learner) {
  const NoiseCalibration& noise = alone.noise;
  if (!noise.unavailable.empty() || !noise.boltzmann) return 1.0;
  double beta = noise.boltzmann->estimate;
  if (noise.against == "true_reward" && alone.trueReward) beta *= alone.trueReward->norm();
  if (!std::isfinite(beta) || beta < 0.0) return 1.0;
  return std::min(beta, learner.bayesBeta) / learner.bayesBeta;
}

}  // namespace respondents_detail

RespondentsLearning learnFromRespondents(const QuerySet& set, const std::vector<AnswerSheet>& sheets,
                                         const QueryDesign* design, const AnswerLearningOptions& options) {
  using namespace respondents_detail;
  if (sheets.empty()) throwInvalid("answers import: no answers to import");
  RespondentsLearning out;
  out.pool = options.pool;
  std::set<std::string> names;
  for (std::size_t r = 0; r < sheets.size(); ++r) {
    if (!sheets[r].respondent.empty() && !names.insert(sheets[r].respondent).second)
      throwInvalid("answers import: respondent \"{}\" appears twice (one answer sheet per respondent)",
                   sheets[r].respondent);
  }
  // Each respondent alone: agreement, noise, held-out regret (no G(D): that is the pooled result's). One respondent
  // pooled by "all" is that respondent alone, the same answers in the same order: learnt once, below.
  const bool alonePooled = sheets.size() == 1 && options.pool == AnswerPooling::All;
  AnswerLearningOptions alone = options;
  alone.volume = false;
  alone.answerScales.clear();
  for (std::size_t r = 0; r < sheets.size(); ++r) {
    RespondentLearning one;
    one.name = respondentName(sheets[r], r);
    one.answers = sheets[r].answers.size();
    if (!alonePooled) one.learning = learnFromAnswers(set, sheets[r].answers, design, alone);
    if (options.pool == AnswerPooling::NoiseWeighted) one.betaScale = betaScale(one.learning, options.learnerOptions);
    out.respondents.push_back(std::move(one));
  }
  // α over the queries (set order), each unit the categories its respondents gave.
  std::vector<std::vector<std::string>> units;
  std::vector<std::string> order;
  for (const Query& q : set.queries) {
    order.push_back(q.id);
    std::vector<std::string> unit;
    for (const AnswerSheet& sheet : sheets)
      for (const QueryAnswer& a : sheet.answers)
        if (a.id == q.id && !isAbstention(a)) unit.push_back(answerCategory(a));
    units.push_back(std::move(unit));
  }
  out.agreement = krippendorffAlphaNominal(units);

  // The pooled answers.
  const bool several = sheets.size() > 1;
  std::vector<QueryAnswer> pooled;
  std::vector<std::string> owners;
  AnswerLearningOptions pooling = options;
  pooling.answerScales.clear();
  if (options.pool == AnswerPooling::Majority) {
    std::vector<std::vector<QueryAnswer>> all;
    for (const AnswerSheet& sheet : sheets) all.push_back(sheet.answers);
    out.majority = majorityAnswers(all, order);
    pooled = out.majority.answers;
  } else {
    for (std::size_t r = 0; r < sheets.size(); ++r)
      for (const QueryAnswer& a : sheets[r].answers) {
        pooled.push_back(a);
        owners.push_back(out.respondents[r].name);
        if (options.pool == AnswerPooling::NoiseWeighted) pooling.answerScales.push_back(out.respondents[r].betaScale);
      }
    if (options.pool == AnswerPooling::NoiseWeighted) pooling.learner = "bayesian";
  }
  out.pooled = learnFromAnswers(set, pooled, design, pooling);
  if (alonePooled) {
    out.respondents.front().learning = out.pooled;
    out.respondents.front().learning.volume.reset();
  }
  if (several && !owners.empty())
    for (std::size_t i = 0; i < owners.size(); ++i) out.pooled.answers[i].respondent = owners[i];
  return out;
}

nlohmann::ordered_json toJson(const RespondentsLearning& learning) {
  using Json = nlohmann::ordered_json;
  Json out = toJson(learning.pooled);
  out["pool"] = std::string(toString(learning.pool));
  Json respondents = Json::array();
  for (const RespondentLearning& r : learning.respondents) {
    Json j;
    j["name"] = r.name;
    j["answers"] = r.answers;
    const DesignAgreement agreement = designAgreement(r.learning);
    j["answers_with_design"] = agreement.answers;
    j["agreeing_with_design"] = agreement.agreeing;
    j["agreement"] = agreement.answers
                         ? Json(static_cast<double>(agreement.agreeing) / static_cast<double>(agreement.answers))
                         : Json();
    j["skipped"] = r.learning.skipped;
    j["attention_checks"] = {{"answered", r.learning.attentionChecks}, {"passed", r.learning.attentionPassed}};
    j["learner_name"] = r.learning.learner;
    j["weights"] = vectorJson(r.learning.learned.weights);
    j["contradictory"] = r.learning.contradictory;
    j["noise"] = toJson(r.learning.noise);
    if (learning.pool == AnswerPooling::NoiseWeighted) j["beta_scale"] = r.betaScale;
    j["heldout"] = r.learning.heldOutRegret ? regretJson(*r.learning.heldOutRegret) : Json();
    respondents.push_back(std::move(j));
  }
  out["respondents"] = std::move(respondents);
  const NominalAlpha& a = learning.agreement;
  Json agreement;
  agreement["measure"] = "krippendorff-alpha-nominal";
  agreement["alpha"] = a.alpha ? Json(*a.alpha) : Json();
  if (!a.alpha) agreement["undefined"] = a.undefined;
  agreement["questions"] = a.units;
  agreement["pairable_answers"] = a.pairableValues;
  agreement["observed_disagreement"] = a.observedDisagreement;
  agreement["expected_disagreement"] = a.expectedDisagreement;
  out["agreement"] = std::move(agreement);
  if (learning.pool == AnswerPooling::Majority) {
    Json ties = Json::array();
    for (const MajorityTie& t : learning.majority.ties)
      ties.push_back({{"id", t.id}, {"tied", t.tied}, {"chosen", learning.respondents[t.chosenRespondent].name}});
    Json majority;
    majority["answers"] = learning.majority.answers.size();
    majority["ties"] = std::move(ties);
    out["majority"] = std::move(majority);
  }
  return out;
}

namespace respondents_detail {

inline constexpr std::string_view kPoolAnswersFormat = "hscot-pool-answers";

/// answered.json: one respondent's answers file, or the per-respondent file (QuestionPool).
std::string answeredJson(const QuestionPool& pool) {
  if (pool.sheets.size() == 1) return answerSheetJson(pool.sheets.front()).dump(1) + "\n";
  nlohmann::ordered_json out = queriesFileHeader(kPoolAnswersFormat, pool.candidates.exportId);
  nlohmann::ordered_json sheets = nlohmann::ordered_json::array();
  for (const AnswerSheet& sheet : pool.sheets) sheets.push_back(answerSheetJson(sheet));
  out["respondents"] = std::move(sheets);
  return out.dump(1) + "\n";
}

/// The queries an answer sheet of export `exportId` answers in `folder`: queries.json, or in a question pool an
/// earlier batch of `queries next` (batches/<export id>.json); queries.json when neither matches (its reader then
/// names the mismatch).
const QuerySet& answeredSet(const std::filesystem::path& folder, const QuerySet& shown, const std::string& exportId,
                            std::map<std::string, QuerySet>& batches) {
  if (exportId == shown.exportId) return shown;
  if (const auto it = batches.find(exportId); it != batches.end()) return it->second;
  const bool safe = !exportId.empty() && exportId.size() <= 64 &&
                    std::all_of(exportId.begin(), exportId.end(), [](char c) { return std::isalnum(
                        static_cast<unsigned char>(c)) != 0; });
  const std::filesystem::path file = folder / "batches" / (exportId + ".json");
  if (!safe || !isPresent(folder / "candidates.json") || !isPresent(file)) return shown;
  return batches.emplace(exportId, readQuerySet(file)).first->second;
}

/// Validated sheets: each read back from its JSON against the queries it answers (`sources` name them).
std::vector<std::pair<AnswerSheet, const QuerySet*>> validatedSheets(
    const std::filesystem::path& folder, const QuerySet& shown, const std::vector<AnswerSheet>& sheets,
    const std::vector<std::string>& sources, std::map<std::string, QuerySet>& batches) {
  std::vector<std::pair<AnswerSheet, const QuerySet*>> out;
  for (std::size_t r = 0; r < sheets.size(); ++r) {
    const QuerySet& set = answeredSet(folder, shown, sheets[r].exportId, batches);
    nlohmann::json json = nlohmann::json::parse(answerSheetJson(sheets[r]).dump());
    out.emplace_back(answerSheetFromJson(json, sources[r], set), &set);
  }
  return out;
}

/// DIR's queries.json, or a one-line error when DIR is no export.
QuerySet shownQueries(const std::filesystem::path& folder) {
  if (!isPresent(folder / "queries.json"))
    throwInvalid("answers import: {} has no queries.json (export queries first: hscot queries export)",
                 folder.string());
  return readQuerySet(folder / "queries.json");
}

/// The import of sheets already validated against the queries they answer (`valid`; `shown` is DIR's queries.json).
RespondentsLearning importValidSheets(const std::filesystem::path& folder, const QuerySet& shown,
                                      const std::vector<std::pair<AnswerSheet, const QuerySet*>>& valid,
                                      const std::vector<std::string>& sources, const std::filesystem::path& out,
                                      const AnswerLearningOptions& options) {
  if (valid.empty()) throwInvalid("answers import: no answers to import");
  std::set<std::string> names;
  for (std::size_t r = 0; r < valid.size(); ++r)
    if (!valid[r].first.respondent.empty() && !names.insert(valid[r].first.respondent).second)
      throwInvalid("{}: respondent \"{}\" appears twice (one answer sheet per respondent)", sources[r],
                   valid[r].first.respondent);
  if (isPresent(folder / "candidates.json")) {
    QuestionPool pool = readQuestionPool(folder);
    for (std::size_t r = 0; r < valid.size(); ++r) {
      const AnswerSheet& sheet = valid[r].first;
      const QuerySet* set = valid[r].second;
      // The same respondent (by name; the unnamed one) as before gets the answers added.
      auto it = std::find_if(pool.sheets.begin(), pool.sheets.end(),
                             [&](const AnswerSheet& s) { return s.respondent == sheet.respondent; });
      if (it == pool.sheets.end()) {
        pool.sheets.push_back({pool.candidates.exportId, sheet.respondent, {}});
        it = std::prev(pool.sheets.end());
      }
      for (const QueryAnswer& a : sheet.answers) {
        if (std::any_of(it->answers.begin(), it->answers.end(), [&](const QueryAnswer& b) { return b.id == a.id; }))
          throwInvalid("{}: query \"{}\" was answered in an earlier round by {} (answered.json)", sources[r], a.id,
                       sheet.respondent.empty() ? "this respondent" : "\"" + sheet.respondent + "\"");
        const Query* q = pool.candidates.find(a.id);
        if (!q || !(*q == *set->find(a.id)))
          throwInvalid("{}: query \"{}\" is not the pool's query of that id", sources[r], a.id);
        it->answers.push_back(a);
      }
    }
    AnswerLearningOptions pooled = options;
    pooled.demonstratorKnowsTruth = false;
    const RespondentsLearning learning =
        learnFromRespondents(pool.candidates, pool.sheets, pool.design ? &*pool.design : nullptr, pooled);
    writeFilesAtomically({{folder / "answered.json", answeredJson(pool)}, {out, toJson(learning).dump(1) + "\n"}});
    return learning;
  }
  std::optional<QueryDesign> design;
  if (isPresent(folder / "design.json")) {
    const std::filesystem::path file = folder / "design.json";
    design = designFromJson(parseJsonDocument(readTextFile(file), file.string()), file.string(), shown);
  }
  std::vector<AnswerSheet> plain;
  for (const auto& v : valid) plain.push_back(v.first);
  const RespondentsLearning learning = learnFromRespondents(shown, plain, design ? &*design : nullptr, options);
  writeFileAtomically(out, toJson(learning).dump(1) + "\n");
  return learning;
}

}  // namespace respondents_detail

QuestionPool readQuestionPool(const std::filesystem::path& folder) {
  QuestionPool pool{readQuerySet(folder / "candidates.json"), {}, std::nullopt, {}};
  const std::filesystem::path answered = folder / "answered.json";
  if (isPresent(answered)) {
    const nlohmann::json json = parseJsonDocument(readTextFile(answered), answered.string());
    if (json.is_object() && json.contains("format") && json["format"] == respondents_detail::kPoolAnswersFormat) {
      const std::string where = answered.string();
      requireKnownKeys(json, {"format", "version", "export_id", "respondents"}, where);
      const auto version = json.find("version");
      if (version == json.end() || *version != 1)
        throwInvalid("{}: unsupported {} version {} (this hscot reads version 1)", where,
                     respondents_detail::kPoolAnswersFormat, version == json.end() ? "(none)" : version->dump());
      const auto id = json.find("export_id");
      if (id == json.end() || !id->is_string() || id->get<std::string>() != pool.candidates.exportId)
        throwInvalid("{}: the answers are not for the pool's export {}", where, pool.candidates.exportId);
      const auto sheets = json.find("respondents");
      if (sheets == json.end() || !sheets->is_array()) throwInvalid("{}.respondents: expected an array", where);
      std::set<std::string> names;
      for (std::size_t r = 0; r < sheets->size(); ++r) {
        const std::string at = fmt::format("{}: respondents[{}]", where, r);
        pool.sheets.push_back(answerSheetFromJson((*sheets)[r], at, pool.candidates));
        if (!names.insert(pool.sheets.back().respondent).second)
          throwInvalid("{}: respondent \"{}\" appears twice", at, pool.sheets.back().respondent);
      }
    } else {
      pool.sheets.push_back(answerSheetFromJson(json, answered.string(), pool.candidates));
    }
    for (const AnswerSheet& sheet : pool.sheets)
      pool.answered.insert(pool.answered.end(), sheet.answers.begin(), sheet.answers.end());
  }
  const std::filesystem::path design = folder / "design.json";
  if (isPresent(design))
    pool.design = designFromJson(parseJsonDocument(readTextFile(design), design.string()), design.string(),
                                 pool.candidates);
  return pool;
}

RespondentsLearning importAnswerSheets(const std::filesystem::path& folder, const std::vector<AnswerSheet>& sheets,
                                       const std::filesystem::path& out, const AnswerLearningOptions& options) {
  using namespace respondents_detail;
  std::vector<std::string> sources;
  for (std::size_t r = 0; r < sheets.size(); ++r)
    sources.push_back(fmt::format("answer sheet {} ({})", r + 1, respondentName(sheets[r], r)));
  const QuerySet shown = shownQueries(folder);
  std::map<std::string, QuerySet> batches;  // the earlier batches the sheets answer (valid points into it)
  const auto valid = validatedSheets(folder, shown, sheets, sources, batches);
  return importValidSheets(folder, shown, valid, sources, out, options);
}

RespondentsLearning importAnswerFiles(const std::filesystem::path& folder,
                                      const std::vector<std::filesystem::path>& answers,
                                      const std::filesystem::path& out, const AnswerLearningOptions& options) {
  namespace fs = std::filesystem;
  if (answers.empty()) throwInvalid("answers import: no answers file given");
  std::set<fs::path> seen;
  for (const fs::path& file : answers) {
    (void)requireInputFile(file);  // a FIFO, a device or a huge file is refused before any work
    std::error_code ec;
    const fs::path canonical = fs::weakly_canonical(file, ec);
    if (!seen.insert(ec ? file : canonical).second)
      throwInvalid("answers import: {} is given twice (one answers file per respondent)", file.string());
  }
  const QuerySet shown = respondents_detail::shownQueries(folder);
  std::map<std::string, QuerySet> batches;  // the earlier batches the files answer (valid points into it)
  std::vector<std::pair<AnswerSheet, const QuerySet*>> valid;
  std::vector<std::string> sources;
  for (const fs::path& file : answers) {
    const nlohmann::json json = parseJsonDocument(readTextFile(file), file.string());
    std::string exportId;
    if (json.is_object() && json.contains("export_id") && json["export_id"].is_string())
      exportId = json["export_id"].get<std::string>();
    const QuerySet& set = respondents_detail::answeredSet(folder, shown, exportId, batches);
    valid.emplace_back(answerSheetFromJson(json, file.string(), set), &set);
    sources.push_back(file.string());
  }
  return respondents_detail::importValidSheets(folder, shown, valid, sources, out, options);
}

AnswerLearning importAnswers(const std::filesystem::path& folder, const std::filesystem::path& answersFile,
                             const std::filesystem::path& out, const AnswerLearningOptions& options) {
  return importAnswerFiles(folder, {answersFile}, out, options).pooled;
}

}  // namespace hscot
