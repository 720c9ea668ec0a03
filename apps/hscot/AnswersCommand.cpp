// hscot answers import|simulate: learn from a person's answers to exported queries (queries/AnswerImport.hpp), or
// write the answers of a simulated respondent (queries/SimulatedRespondent.hpp). docs/queries.md.
#include "Commands.hpp"
#include "OptionChecks.hpp"

#include "hscot/learning/LearnerRegistry.hpp"
#include "hscot/queries/AnswerImport.hpp"
#include "hscot/queries/SimulatedRespondent.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <memory>

namespace hscot::cli {
namespace {

struct ImportOptions {
  std::string folder;
  std::string answers;
  std::string out;
  std::string learner = "max-margin";
  std::uint64_t seed = 1;
  unsigned threads = 0;
  bool volume = true;
};

void runImport(const ImportOptions& o) {
  AnswerLearningOptions options;
  options.learner = o.learner;
  (void)learnerNamed(o.learner);  // an unknown learner is an error before anything is read
  options.seed = o.seed;
  options.threads = o.threads;
  options.volume = o.volume;
  const AnswerLearning learned = importAnswers(o.folder, o.answers, o.out, options);
  std::size_t rows = 0;
  for (const LearnedAnswer& a : learned.answers) rows += a.rows.size();
  fmt::print("{} answers of {} queries: {} rows; learner {} status {}\n", learned.answers.size(), learned.queries,
             rows, learned.learner, toString(learned.learned.status));
  if (learned.contradictory)
    fmt::print("the answers contradict each other (no reward satisfies them all); conflicting: {}\n",
               fmt::join(learned.conflict, ", "));
  if (learned.volume) fmt::print("G(D) = {:.4g}", learned.volume->value);
  fmt::print("; blind directions {}\n", learned.blindSpots.linealityDimension);
  if (learned.heldOutRegret) fmt::print("held-out regret {:.6g}\n", learned.heldOutRegret->meanRegret);
  const NoiseCalibration& noise = learned.noise;
  const std::string against = noise.against == "true_reward" ? "the true reward" : "the learned reward (noise underestimated)";
  if (noise.unavailable.empty())
    fmt::print("noise: boltzmann {}, mistake {} from {} comparisons against {}\n", summary(*noise.boltzmann),
               summary(*noise.mistake), noise.boltzmann->answersUsed, against);
  else
    fmt::print("noise: not estimated ({})\n", noise.unavailable);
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
  imp->add_option("ANSWERS", i->answers, "the answers file (answers.json)")->required()->check(kNonEmptyPath);
  imp->add_option("--out", i->out, "the learned reward's file (LEARNED.json)")->required()->check(kNonEmptyPath);
  imp->add_option("--learner", i->learner, "the learner: " + learnerNames());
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
