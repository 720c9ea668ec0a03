// hscot answers import|simulate: learn from a person's answers to exported queries (queries/AnswerImport.hpp), or
// write the answers of a simulated respondent (queries/SimulatedRespondent.hpp). docs/queries.md.
#include "Commands.hpp"
#include "OptionChecks.hpp"

#include "hscot/core/Error.hpp"
#include "hscot/learning/LearnerRegistry.hpp"
#include "hscot/queries/AnswerImport.hpp"
#include "hscot/queries/SimulatedRespondent.hpp"
#include "hscot/study/StudyAnswers.hpp"
#include "hscot/study/StudyDatabase.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace hscot::cli {
namespace {

struct ImportOptions {
  std::string folder;
  std::vector<std::string> answers;
  std::string out;
  std::string pool = "all";
  std::string learner = "max-margin";
  std::uint64_t seed = 1;
  unsigned threads = 0;
  bool volume = true;
};

std::string noiseLine(const NoiseCalibration& noise) {
  const std::string against =
      noise.against == "true_reward" ? "the true reward" : "the learned reward (noise underestimated)";
  if (!noise.unavailable.empty()) return fmt::format("not estimated ({})", noise.unavailable);
  return fmt::format("boltzmann {}, mistake {} from {} comparisons against {}", summary(*noise.boltzmann),
                     summary(*noise.mistake), noise.boltzmann->answersUsed, against);
}

void runImport(const ImportOptions& o) {
  AnswerLearningOptions options;
  options.learner = o.learner;
  (void)learnerNamed(o.learner);  // an unknown learner is an error before anything is read
  options.pool = parseAnswerPooling(o.pool);
  options.seed = o.seed;
  options.threads = o.threads;
  options.volume = o.volume;
  // No answers files: the study server's database in DIR (every respondent's current answers).
  const std::filesystem::path database = std::filesystem::path(o.folder) / kStudyDatabaseFile;
  if (o.answers.empty() && !std::filesystem::exists(database))
    throwInvalid("answers import: give the answers files, or serve {} first (hscot queries serve): it has no {}",
                 o.folder, kStudyDatabaseFile);
  std::vector<std::filesystem::path> files(o.answers.begin(), o.answers.end());
  const RespondentsLearning all = o.answers.empty()
                                      ? importAnswerSheets(o.folder, readStudyAnswers(o.folder), o.out, options)
                                      : importAnswerFiles(o.folder, files, o.out, options);
  if (o.answers.empty()) fmt::print("read {} respondents' answers from {}\n", all.respondents.size(), database.string());
  if (all.respondents.size() > 1) {
    for (const RespondentLearning& r : all.respondents) {
      fmt::print("respondent \"{}\": {} answers", r.name, r.answers);
      if (const DesignAgreement agreement = designAgreement(r.learning); agreement.answers)
        fmt::print(", agreement with the design {:.4g} ({} of {})",
                   static_cast<double>(agreement.agreeing) / static_cast<double>(agreement.answers),
                   agreement.agreeing, agreement.answers);
      if (r.learning.skipped) fmt::print(", {} skipped", r.learning.skipped);
      if (r.learning.attentionChecks)
        fmt::print(", attention checks passed {} of {}", r.learning.attentionPassed, r.learning.attentionChecks);
      if (r.learning.heldOutRegret) fmt::print(", held-out regret alone {:.6g}", r.learning.heldOutRegret->meanRegret);
      if (all.pool == AnswerPooling::NoiseWeighted) fmt::print(", β scale {:.4g}", r.betaScale);
      fmt::print("\n  noise: {}\n", noiseLine(r.learning.noise));
    }
    const NominalAlpha& a = all.agreement;
    if (a.alpha)
      fmt::print("agreement between respondents: Krippendorff's alpha = {:.4g} over {} questions ({} answers)\n",
                 *a.alpha, a.units, a.pairableValues);
    else
      fmt::print("agreement between respondents: Krippendorff's alpha undefined ({})\n", a.undefined);
    if (all.pool == AnswerPooling::Majority) {
      fmt::print("majority: {} answers, {} ties\n", all.majority.answers.size(), all.majority.ties.size());
      for (const MajorityTie& t : all.majority.ties)
        fmt::print("  tie on {}: {} answers tied, took {}'s\n", t.id, t.tied.size(),
                   all.respondents[t.chosenRespondent].name);
    }
    fmt::print("pooled ({}):\n", toString(all.pool));
  }
  const AnswerLearning& learned = all.pooled;
  std::size_t rows = 0;
  for (const LearnedAnswer& a : learned.answers) rows += a.rows.size();
  fmt::print("{} answers of {} queries: {} rows; learner {} status {}\n", learned.answers.size(), learned.queries,
             rows, learned.learner, toString(learned.learned.status));
  if (learned.contradictory) {
    std::vector<std::string> conflict;  // "id" or, with several respondents, "id (respondent)"
    for (std::size_t c = 0; c < learned.conflict.size(); ++c) {
      const std::size_t k = c < learned.conflictAnswers.size() ? learned.conflictAnswers[c] : learned.answers.size();
      const bool named = k < learned.answers.size() && !learned.answers[k].respondent.empty();
      conflict.push_back(named ? fmt::format("{} ({})", learned.conflict[c], learned.answers[k].respondent)
                               : learned.conflict[c]);
    }
    fmt::print("the answers contradict each other (no reward satisfies them all); conflicting: {}\n",
               fmt::join(conflict, ", "));
  }
  if (learned.skipped) fmt::print("{} skipped (can't tell: no rows)\n", learned.skipped);
  if (learned.attentionChecks)
    fmt::print("attention checks passed {} of {} (scored, not learnt from)\n", learned.attentionPassed,
               learned.attentionChecks);
  if (learned.volume) fmt::print("G(D) = {:.4g}", learned.volume->value);
  fmt::print("; blind directions {}\n", learned.blindSpots.linealityDimension);
  if (learned.heldOutRegret) fmt::print("held-out regret {:.6g}\n", learned.heldOutRegret->meanRegret);
  fmt::print("noise: {}\n", noiseLine(learned.noise));
  fmt::print("wrote {}\n", o.out);
}

struct SimulateOptions {
  std::string folder;
  std::string teacher = "rational";
  std::uint64_t seed = 1;
  std::string out;
};

void runSimulate(const SimulateOptions& o) {
  const AnswerSheet sheet = simulateAnswerFile(o.folder, parseTeacherModel(o.teacher), o.seed, o.out);
  fmt::print("wrote {} answers ({}) to {}\n", sheet.answers.size(), sheet.respondent, o.out);
}

}  // namespace

void addAnswersCommand(CLI::App& app) {
  CLI::App* answers = app.add_subcommand("answers", "answers to exported queries: learn from them, or simulate them");
  answers->require_subcommand(1);

  auto i = std::make_shared<ImportOptions>();
  CLI::App* imp = answers->add_subcommand("import", "validate answers, turn them into rows and learn a reward");
  imp->add_option("DIR", i->folder, "the folder of hscot queries export")->required()->check(kNonEmptyPath);
  imp->add_option("ANSWERS", i->answers,
                  "the answers files (answers.json), one per respondent; none: DIR's study database (answers.sqlite)")
      ->check(kNonEmptyPath);
  imp->add_option("--out", i->out, "the learned reward's file (LEARNED.json)")->required()->check(kNonEmptyPath);
  imp->add_option("--learner", i->learner, "the learner: " + learnerNames());
  imp->add_option("--pool", i->pool, "several respondents: all, majority or noise-weighted (Bayesian, own β each)");
  imp->add_option("--seed", i->seed, "the G(D) estimate's and a stochastic learner's stream")->check(seedValue());
  imp->add_option("--threads", i->threads, "0 = every core")->check(threadCount());
  imp->add_flag("!--no-volume", i->volume, "do not estimate G(D) (the slowest part of an import)");
  imp->callback([i] { runImport(*i); });

  auto s = std::make_shared<SimulateOptions>();
  CLI::App* sim = answers->add_subcommand("simulate", "answer a folder's queries as a simulated respondent");
  sim->add_option("DIR", s->folder, "the folder of hscot queries export or next")->required()->check(kNonEmptyPath);
  sim->add_option("--teacher", s->teacher, "rational, boltzmann:BETA or mistake:P");
  sim->add_option("--seed", s->seed, "the respondent's stream")->check(seedValue());
  sim->add_option("--out", s->out, "the answers file to write")->required()->check(kNonEmptyPath);
  sim->callback([s] { runSimulate(*s); });
}

}  // namespace hscot::cli
