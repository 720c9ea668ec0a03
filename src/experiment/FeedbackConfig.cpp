#include "hscot/experiment/FeedbackConfig.hpp"

#include "hscot/core/AtomicFile.hpp"
#include "hscot/core/Error.hpp"
#include "hscot/env/Registry.hpp"
#include "FeedbackSections.hpp"

#include <cmath>
#include <limits>
#include <map>
#include <set>

namespace hscot {

using config::Section;

void readFeedbackSections(const Section& top, FeedbackConfig& config) {
  const std::string& src = top.source();
  const Section environment(top.table("environment"), "environment", src,
                            {"family", "seed", "count", "heldout_fraction"});
  environment.read("family", config.family);
  bool known = false;
  for (const RegistryEntry& entry : environmentRegistry()) known = known || entry.name == config.family;
  if (!known) {
    std::string list;
    for (const RegistryEntry& entry : environmentRegistry()) list += (list.empty() ? "" : ", ") + entry.name;
    environment.fail("family", fmt::format("unknown environment '{}' (known: {})", config.family, list));
  }
  std::int64_t seed = static_cast<std::int64_t>(config.seed);
  environment.read("seed", seed, 0, std::numeric_limits<std::int64_t>::max());
  config.seed = static_cast<std::uint64_t>(seed);
  environment.read("count", config.environments, 0, 1'000'000);
  environment.read("heldout_fraction", config.heldoutFraction);
  if (!(config.heldoutFraction >= 0.0 && config.heldoutFraction < 1.0))
    environment.fail("heldout_fraction", fmt::format("{} is not in [0, 1)", config.heldoutFraction));

  FeedbackSettings& fb = config.feedback;
  const Section feedback(top.table("feedback"), "feedback", src,
                         {"modalities", "always_add_demonstrations", "trajs_per_state", "max_horizon", "total_budget",
                          "correction_trials", "demonstration", "estop", "beta"});
  if (const toml::node* node = feedback.find("modalities")) {
    const toml::array* list = node->as_array();
    if (list == nullptr) feedback.fail("modalities", "expected an array of modality names");
    fb.modalities.clear();
    for (const toml::node& item : *list) {
      const auto name = item.value_exact<std::string>();
      const auto modality = name ? modalityFromString(*name) : std::nullopt;
      if (!modality)
        feedback.fail("modalities", fmt::format("unknown modality {} (expected demonstration, comparison, estop or "
                                                "correction)", name ? "\"" + *name + "\"" : std::string("(not a string)")));
      for (const Modality m : fb.modalities)
        if (m == *modality) feedback.fail("modalities", fmt::format("\"{}\" is listed twice", *name));
      fb.modalities.push_back(*modality);
    }
    if (fb.modalities.empty()) feedback.fail("modalities", "is empty: request at least one modality");
  }
  feedback.read("always_add_demonstrations", fb.alwaysAddDemonstrations);
  constexpr int kMaxCount = 100'000'000;
  feedback.read("trajs_per_state", fb.trajsPerState, 1, kMaxCount);
  feedback.read("max_horizon", fb.maxHorizon, 1, kMaxCount);
  feedback.read("total_budget", fb.totalBudget, 0, kMaxCount);
  feedback.read("correction_trials", fb.correctionTrials, 0, kMaxCount);

  const Section demo(feedback.table("demonstration"), "feedback.demonstration", src,
                     {"candidates", "count", "length", "tie_rows"});
  demo.readChoice("candidates", fb.demoCandidates,
                  std::map<std::string, DemonstrationCandidates>{{"every-state", DemonstrationCandidates::EveryState},
                                                                 {"sampled-states", DemonstrationCandidates::SampledStates},
                                                                 {"trajectories", DemonstrationCandidates::Trajectories}});
  demo.read("count", fb.demoCount, 1, kMaxCount);
  demo.read("length", fb.demoLength, 1, kMaxCount);
  demo.read("tie_rows", fb.demoTieRows);

  const Section estop(feedback.table("estop"), "feedback.estop", src, {"halt", "rule", "reference_beta"});
  estop.readChoice("halt", fb.estopHalt,
                   std::map<std::string, EStopHalt>{{"stay", EStopHalt::Stay}, {"truncate", EStopHalt::Truncate}});
  estop.readChoice("rule", fb.estopRule,
                   std::map<std::string, EStopRule>{{"best-halted-return", EStopRule::BestHaltedReturn},
                                                    {"reference", EStopRule::Reference}});
  estop.read("reference_beta", fb.estopReferenceBeta);
  if (!(fb.estopReferenceBeta > 0.0) || std::isinf(fb.estopReferenceBeta))
    estop.fail("reference_beta", fmt::format("β of the reference rule must be positive and finite, got {}",
                                             fb.estopReferenceBeta));

  std::set<std::string> modalityNames;
  for (const Modality m : kAllModalities) modalityNames.insert(std::string(toString(m)));
  const Section beta(feedback.table("beta"), "feedback.beta", src, modalityNames);
  for (const Modality m : kAllModalities) {
    const std::string key(toString(m));
    double& value = fb.beta[static_cast<std::size_t>(m)];
    beta.read(key, value);
    if (!(value > 0.0)) beta.fail(key, fmt::format("β must be positive (inf for the rational teacher), got {}", value));
  }

  const Section run(top.table("run"), "run", src, {"threads"});
  int threads = 0;
  run.read("threads", threads, 0, 4096);
  config.threads = static_cast<unsigned>(threads);

  try {
    fb.validate();
  } catch (const std::invalid_argument& error) {
    throwInvalid("{}: {}", src, error.what());
  }
}

FeedbackConfig parseFeedbackConfig(std::string_view text, std::string_view source) {
  const toml::table root = config::parseToml(text, source);
  FeedbackConfig config;
  readFeedbackSections(Section(&root, "", std::string(source), {"environment", "feedback", "run"}), config);
  return config;
}

FeedbackConfig readFeedbackConfig(const std::filesystem::path& path) {
  return parseFeedbackConfig(readTextFile(path), path.string());
}

EnvironmentFamily makeConfiguredFamily(const FeedbackConfig& config) {
  EnvironmentFamily family = makeEnvironmentFamily(config.family, config.seed);
  if (config.environments > 0) {
    const auto count = static_cast<std::size_t>(config.environments);
    if (count > family.size())
      throwInvalid("environment.count = {}: family '{}' has only {} members", count, config.family, family.size());
    family.mdps.erase(family.mdps.begin() + static_cast<std::ptrdiff_t>(count), family.mdps.end());
    if (family.layouts.size() > count)
      family.layouts.erase(family.layouts.begin() + static_cast<std::ptrdiff_t>(count), family.layouts.end());
  }
  return family;
}

}  // namespace hscot
