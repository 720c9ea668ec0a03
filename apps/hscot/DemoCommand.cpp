// hscot demo: the main job until the teaching pipeline exists (run/SolverDemo.hpp).
#include "Commands.hpp"
#include "OptionChecks.hpp"

#include "hscot/core/AtomicFile.hpp"
#include "hscot/core/Parallel.hpp"
#include "hscot/env/Registry.hpp"
#include "hscot/run/SolverDemo.hpp"

#include <fmt/format.h>

namespace hscot::cli {
namespace {

struct DemoOptions {
  SolverDemoOptions demo;
  std::string out = "results/demo";
};

void runDemo(const DemoOptions& options) {
  const unsigned threads = options.demo.threads == 0 ? defaultThreadCount() : options.demo.threads;
  fmt::print("hscot {}: environment and solver demo (seed {}, {} thread{})\n", HSCOT_VERSION, options.demo.seed,
             threads, threads == 1 ? "" : "s");
  fmt::print("Each family is generated, every member solved by value iteration under w*, and the solvers are\n"
             "cross-checked: |Q* - w*.psi| (successor features) and |V^greedy - V*| (exact policy evaluation).\n\n");
  const SolverDemoResult result = runSolverDemo(options.demo);
  fmt::print("{:<18} {:>3} {:>9} {:>2} {:>10} {:>21} {:>9} {:>10} {:>10} {:>8}\n", "family", "K", "states", "d",
             "VI sweeps", "V* range", "tied/env", "|Q-w.psi|", "|V^g-V*|", "time");
  for (const FamilySolveSummary& f : result.families) {
    const std::string states =
        f.minStates == f.maxStates ? fmt::format("{}", f.minStates) : fmt::format("{}-{}", f.minStates, f.maxStates);
    fmt::print("{:<18} {:>3} {:>9} {:>2} {:>10.0f} {:>21} {:>9.1f} {:>10.1e} {:>10.1e} {:>6.0f}ms{}\n", f.name,
               f.members, states, f.featureDim, f.meanIterations,
               fmt::format("[{:.3f}, {:.3f}]", f.minValue, f.maxValue), f.meanTiedStates, f.maxSuccessorFeatureError,
               f.maxPolicyEvaluationError, 1000 * f.seconds, f.allConverged ? "" : "  (VI not converged)");
  }
  const std::string path = options.out + "/summary.json";
  writeFileAtomically(path, toJson(result).dump(2) + "\n");
  fmt::print("\nwrote {}\n", path);
}

}  // namespace

void addDemoCommand(CLI::App& app) {
  auto options = std::make_shared<DemoOptions>();
  CLI::App* demo = app.add_subcommand("demo", "generate every registered family, solve it and cross-check the solvers");
  demo->add_option("--seed", options->demo.seed, "root seed")->check(seedValue())->capture_default_str();
  demo->add_option("--threads", options->demo.threads, "threads (0 = every core)")->check(threadCount())->capture_default_str();
  demo->add_option("--family", options->demo.families, "only these registry names (repeatable)");
  demo->add_option("--out", options->out, "output folder")->check(kNonEmptyPath)->capture_default_str();
  demo->callback([options] { runDemo(*options); });
}

}  // namespace hscot::cli
