// hscot env list | show | export | import
#include "Commands.hpp"
#include "Format.hpp"
#include "MdpSource.hpp"

#include "hscot/env/PolicyText.hpp"
#include "hscot/env/LayoutText.hpp"
#include "hscot/env/Registry.hpp"
#include "hscot/mdp/ValueIteration.hpp"

#include <fmt/format.h>

#include <limits>

namespace hscot::cli {
namespace {

void printSummary(const MdpDocument& document) {
  const Mdp& mdp = document.mdp;
  fmt::print("{}\n", mdp.name().empty() ? "(unnamed MDP)" : mdp.name());
  if (document.family)
    fmt::print("family {}, member {}, seed {}\n", *document.family, document.index.value_or(0), document.seed.value_or(0));
  fmt::print("S = {} states ({} terminal), A = {} actions ({}), d = {} features ({}), gamma = {}\n", mdp.numStates(),
             mdp.terminals().size(), mdp.numActions(), join(mdp.actionNames()), mdp.featureDim(),
             join(mdp.featureNames()), mdp.gamma());
  if (document.trueReward) fmt::print("w* = {}\n", formatVector(*document.trueReward));
}

void runShow(const MdpArgument& argument) {
  const MdpDocument document = loadMdp(argument);
  printSummary(document);
  if (document.layout) fmt::print("\nlayout:\n{}", toAsciiLayout(*document.layout));
  if (!document.trueReward) {
    fmt::print("\n(no true reward recorded: no policy to draw)\n");
    return;
  }
  const ValueIterationResult solution = solveValueIteration(document.mdp, *document.trueReward);
  if (document.mdp.hasLabels())
    fmt::print("\noptimal policy under w* (all tied optimal actions):\n{}",
               renderOptimalPolicy(document.mdp, solution, document.layout));
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (StateId s = 0; s < document.mdp.numStates(); ++s)
    if (!document.mdp.isTerminal(s)) {
      lo = std::min(lo, solution.values(s));
      hi = std::max(hi, solution.values(s));
    }
  fmt::print("\nV* over non-terminal states in [{:.6g}, {:.6g}]\n", lo, hi);
}

}  // namespace

void addEnvCommands(CLI::App& app) {
  CLI::App* env = app.add_subcommand("env", "list, show, export and import environments");
  env->require_subcommand(1);

  env->add_subcommand("list", "the named environment configurations")->callback([] {
    std::size_t width = 0;
    for (const RegistryEntry& entry : environmentRegistry()) width = std::max(width, entry.name.size());
    for (const RegistryEntry& entry : environmentRegistry())
      fmt::print("{:<{}}  {}\n", entry.name, width, entry.description);
  });

  auto show = std::make_shared<MdpArgument>();
  CLI::App* showCommand = env->add_subcommand("show", "draw a layout and its optimal policy; print S, d, gamma, w*");
  addMdpArgument(*showCommand, *show, "registry name or MDP JSON file");
  showCommand->callback([show] { runShow(*show); });

  auto exported = std::make_shared<MdpArgument>();
  auto out = std::make_shared<std::string>();
  CLI::App* exportCommand = env->add_subcommand("export", "write one member of a family as an MDP JSON file");
  addMdpArgument(*exportCommand, *exported, "registry name");
  exportCommand->add_option("--out", *out, "output JSON file")->required();
  exportCommand->callback([exported, out] {
    const MdpDocument document = loadMdp(*exported);
    writeMdpDocument(document, *out);
    fmt::print("wrote {} ({} states, seed {})\n", *out, document.mdp.numStates(), exported->seed);
  });

  auto file = std::make_shared<std::string>();
  CLI::App* importCommand = env->add_subcommand("import", "validate an MDP JSON file and print its summary");
  importCommand->add_option("FILE", *file, "MDP JSON file")->required();
  importCommand->callback([file] {
    printSummary(readMdpDocument(*file));
    fmt::print("valid\n");
  });
}

}  // namespace hscot::cli
