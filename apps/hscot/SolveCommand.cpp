// hscot solve NAME|FILE.json
#include "Commands.hpp"
#include "OptionChecks.hpp"
#include "Format.hpp"
#include "MdpSource.hpp"

#include "hscot/core/Error.hpp"
#include "hscot/env/Registry.hpp"
#include "hscot/mdp/ValueIteration.hpp"

#include <fmt/format.h>

namespace hscot::cli {
namespace {

struct SolveOptions {
  MdpArgument mdp;
  double epsilon = tolerance::kValueIteration;
  bool listActions = false;
};

void runSolve(const SolveOptions& options) {
  const MdpDocument document = loadMdp(options.mdp);
  if (!document.trueReward)
    throwInvalid("{}: no \"true_reward\" to solve for; add one to the file", options.mdp.name);
  const Mdp& mdp = document.mdp;
  ValueIterationOptions viOptions;
  viOptions.epsilon = options.epsilon;
  const ValueIterationResult solution = solvedOrNamed(options.mdp.name, [&] {
    return solveValueIteration(mdp, *document.trueReward, viOptions);
  });

  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  int tied = 0;
  for (StateId s = 0; s < mdp.numStates(); ++s) {
    if (mdp.isTerminal(s)) continue;
    lo = std::min(lo, solution.values(s));
    hi = std::max(hi, solution.values(s));
    if (solution.optimalActions[static_cast<std::size_t>(s)].size() > 1) ++tied;
  }
  fmt::print("{}: S = {}, A = {}, d = {}, gamma = {}{}\n", mdp.name().empty() ? options.mdp.name : mdp.name(),
             mdp.numStates(), mdp.numActions(), mdp.featureDim(), mdp.gamma(),
             document.seed ? fmt::format(", seed {}", *document.seed) : std::string());
  fmt::print("w* = {}\n", formatVector(*document.trueReward));
  fmt::print("value iteration: {} after {} sweeps, residual {:.3g} (stop at {:.3g})\n", toString(solution.status),
             solution.iterations, solution.residual,
             mdp.gamma() > 0 ? options.epsilon * solution.valueScale * (1 - mdp.gamma()) / mdp.gamma() : 0.0);
  fmt::print("V* over {} non-terminal states in [{:.6g}, {:.6g}]; {} states with tied optimal actions\n",
             mdp.numNonTerminal(), lo, hi, tied);
  if (options.listActions) {
    fmt::print("state  V*            optimal actions\n");
    for (StateId s = 0; s < mdp.numStates(); ++s) {
      std::vector<std::string> names;
      for (const ActionId a : solution.optimalActions[static_cast<std::size_t>(s)])
        names.push_back(mdp.actionNames()[static_cast<std::size_t>(a)]);
      fmt::print("{:<6} {:<13.6g} {}\n", s, solution.values(s), mdp.isTerminal(s) ? "(terminal)" : join(names, " "));
    }
  }
}

}  // namespace

void addSolveCommand(CLI::App& app) {
  auto options = std::make_shared<SolveOptions>();
  CLI::App* solve = app.add_subcommand("solve", "value iteration under w*: V* range, optimal actions, sweeps, residual");
  addMdpArgument(*solve, options->mdp, "registry name or MDP JSON file (with a true_reward)");
  solve->add_option("--epsilon", options->epsilon, "stop when ‖V_{k+1} − V_k‖∞ ≤ ε·ρ·(1−γ)/γ, ρ = max|Φw*|/(1−γ) (relative)")
      ->check(numberIn(1e-300, 1e6))
      ->capture_default_str();
  solve->add_flag("--actions", options->listActions, "list V* and the optimal actions of every state");
  solve->callback([options] { runSolve(*options); });
}

}  // namespace hscot::cli
