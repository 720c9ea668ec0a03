// hscot env list | show | export | import | pack
#include "Commands.hpp"
#include "OptionChecks.hpp"
#include "Format.hpp"
#include "MdpSource.hpp"

#include "hscot/core/AtomicFile.hpp"
#include "hscot/core/Error.hpp"
#include "hscot/env/FamilyKind.hpp"
#include "hscot/env/FamilyPack.hpp"
#include "hscot/env/LayoutText.hpp"
#include "hscot/env/PolicyText.hpp"
#include "hscot/env/Registry.hpp"
#include "hscot/mdp/ValueIteration.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <limits>

namespace hscot::cli {
namespace {

void printSummary(const MdpDocument& document) {
  const Mdp& mdp = document.mdp;
  fmt::print("{}\n", mdp.name().empty() ? "(unnamed MDP)" : mdp.name());
  if (document.family)
    fmt::print("family {}, member {}{}\n", *document.family, document.index.value_or(0),
               document.seed ? fmt::format(", seed {}", *document.seed) : std::string());
  fmt::print("S = {} states ({} terminal), A = {} actions ({}), d = {} features ({}), gamma = {}\n", mdp.numStates(),
             mdp.terminals().size(), mdp.numActions(), join(mdp.actionNames()), mdp.featureDim(),
             join(mdp.featureNames()), mdp.gamma());
  if (document.trueReward) fmt::print("w* = {}\n", formatVector(*document.trueReward));
}

void runShow(const MdpArgument& argument) {
  const MdpDocument document = loadMdp(argument);
  printSummary(document);
  if (document.layout && hasAsciiForm(*document.layout))
    fmt::print("\nlayout:\n{}", toAsciiLayout(*document.layout));
  else if (document.layout)  // the ASCII form has a character for colours 0..9 only
    fmt::print("\n(layout not drawn: its colours go beyond 9, which the ASCII form cannot show; hscot env export "
               "writes the MDP)\n");
  if (!document.trueReward) {
    fmt::print("\n(no true reward recorded: no policy to draw)\n");
    return;
  }
  const ValueIterationResult solution =
      solvedOrNamed(argument.name, [&] { return solveValueIteration(document.mdp, *document.trueReward); });
  if (document.mdp.hasLabels()) {
    try {
      fmt::print("\noptimal policy under w* (all tied optimal actions):\n{}",
                 renderOptimalPolicy(document.mdp, solution, document.layout));
    } catch (const std::invalid_argument& error) {  // valid, only too wide to draw
      fmt::print("\n(optimal policy not drawn: {})\n", error.what());
    }
  }
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (StateId s = 0; s < document.mdp.numStates(); ++s)
    if (!document.mdp.isTerminal(s)) {
      lo = std::min(lo, solution.values(s));
      hi = std::max(hi, solution.values(s));
    }
  fmt::print("\nV* over non-terminal states in [{:.6g}, {:.6g}]\n", lo, hi);
}

void runList(bool parameters) {
  std::size_t width = 0;
  for (const RegistryEntry& entry : environmentRegistry()) width = std::max(width, entry.name.size());
  for (const FamilyKind& kind : familyKinds()) width = std::max(width, kind.name.size());
  fmt::print("named configurations (environment.family; any parameter of the kind can be changed):\n");
  for (const RegistryEntry& entry : environmentRegistry()) {
    fmt::print("{:<{}}  {}\n", entry.name, width, entry.description);
    fmt::print("{:<{}}  {}: {}\n", "", width, entry.kind, entry.spec().parameters.summary());
  }
  fmt::print("\nfamily kinds (environment.family = the kind, at its defaults):\n");
  for (const FamilyKind& kind : familyKinds()) {
    fmt::print("{:<{}}  {}\n", kind.name, width, kind.description);
    if (!parameters) continue;
    for (const ParameterSpec& p : kind.parameters) {
      std::string range;
      if (p.defaultValue.index() <= 1 && std::isfinite(p.min)) range = ", in " + parameterRange(p);
      if (!p.choices.empty()) range = ", one of " + join(p.choices);
      fmt::print("{:<{}}    {:<16} {} (default {}{}): {}\n", "", width, p.key, parameterTypeName(p.defaultValue),
                 formatParameterValue(p.defaultValue), range, p.meaning);
    }
  }
  if (!parameters) fmt::print("\n(hscot env list --parameters describes every parameter)\n");
}

/// DIR/<name>-<NN>.json for every member, the index zero-padded so that names sort in member order.
void runExportAll(const MdpArgument& argument, const std::string& out) {
  const EnvironmentFamily family = loadFamily(argument);
  const std::size_t digits = std::max<std::size_t>(2, fmt::format("{}", family.size() - 1).size());
  std::vector<std::pair<std::filesystem::path, std::string>> files;
  for (std::size_t i = 0; i < family.size(); ++i) {
    files.emplace_back(std::filesystem::path(out) / fmt::format("{}-{:0{}}.json", family.name, i, digits),
                       toJson(memberDocument(family, i)).dump(1) + "\n");
  }
  for (const auto& [path, text] : files) writeFileAtomically(path, text);
  fmt::print("wrote {} MDP JSON files to {} ({}-{:0{}}.json ... {}-{:0{}}.json)\n", files.size(), out, family.name, 0,
             digits, family.name, family.size() - 1, digits);
}

}  // namespace

void addEnvCommands(CLI::App& app) {
  CLI::App* env = app.add_subcommand("env", "list, show, export, import and pack environments");
  env->require_subcommand(1);

  auto listParameters = std::make_shared<bool>(false);
  CLI::App* list = env->add_subcommand("list", "the named configurations, their parameters and the family kinds");
  list->add_flag("--parameters", *listParameters, "describe every parameter of every kind");
  list->callback([listParameters] { runList(*listParameters); });

  auto show = std::make_shared<MdpArgument>();
  CLI::App* showCommand = env->add_subcommand("show", "draw a layout and its optimal policy; print S, d, gamma, w*");
  addMdpArgument(*showCommand, *show, "named configuration, MDP JSON file, family file or layout text");
  showCommand->callback([show] { runShow(*show); });

  auto exported = std::make_shared<MdpArgument>();
  auto out = std::make_shared<std::string>();
  auto all = std::make_shared<bool>(false);
  CLI::App* exportCommand =
      env->add_subcommand("export", "write one member (or --all) of a family as MDP JSON files");
  addMdpArgument(*exportCommand, *exported, "named configuration (or files, a folder or a family file)");
  exportCommand->add_option("--out", *out, "output JSON file (with --all: output folder)")->required()->check(kNonEmptyPath);
  exportCommand->add_flag("--all", *all, "write every member to the folder --out as <family>-<NN>.json");
  exportCommand->callback([exported, out, all] {
    if (out->empty()) throwInvalid("--out: empty path");
    if (*all) return runExportAll(*exported, *out);
    const MdpDocument document = loadMdp(*exported);
    writeMdpDocument(document, *out);
    fmt::print("wrote {} ({} states, seed {})\n", *out, document.mdp.numStates(), exported->seed);
  });

  auto imported = std::make_shared<MdpArgument>();
  CLI::App* importCommand = env->add_subcommand(
      "import", "validate an MDP JSON file, family file or layout text (or a folder of them) and print a summary");
  addMdpArgument(*importCommand, *imported, "MDP JSON file, family file, layout text, folder or glob pattern");
  importCommand->callback([imported] {
    if (!looksLikeFile(imported->name)) throwInvalid("{}: not a file (env import reads files; see env show)", imported->name);
    const EnvironmentFamily family = loadFamily(*imported);
    if (family.size() == 1) {
      MdpArgument one = *imported;
      one.index = 0;
      printSummary(loadMdp(one));
    } else {
      fmt::print("{}: {} environments, d = {}, gamma = {}{}\n", imported->name, family.size(),
                 family.mdps.front().featureDim(), family.mdps.front().gamma(),
                 family.trueReward.size() > 0 ? ", w* = " + formatVector(family.trueReward) : std::string());
    }
    fmt::print("valid\n");
  });

  auto packed = std::make_shared<MdpArgument>();
  auto packOut = std::make_shared<std::string>();
  CLI::App* packCommand = env->add_subcommand("pack", "write a family (files, a folder, a named configuration) as one family file");
  addMdpArgument(*packCommand, *packed, "folder, glob pattern, files or named configuration");
  packCommand->add_option("--out", *packOut, "output family file (JSON)")->required()->check(kNonEmptyPath);
  packCommand->callback([packed, packOut] {
    if (packOut->empty()) throwInvalid("--out: empty path");
    const EnvironmentFamily family = loadFamily(*packed);
    if (family.trueReward.size() == 0)
      throwInvalid("{}: the members carry no true_reward; give one with --true-reward", packed->name);
    writeFamilyPack(packFamily(family), *packOut);
    fmt::print("wrote {} ({} environments, d = {})\n", *packOut, family.size(), family.mdps.front().featureDim());
  });
}

}  // namespace hscot::cli
