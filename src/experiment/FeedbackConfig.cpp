#include "hscot/experiment/FeedbackConfig.hpp"

#include "hscot/core/AtomicFile.hpp"
#include "hscot/core/Error.hpp"
#include "hscot/env/Registry.hpp"

#include <toml++/toml.h>

#include <cmath>
#include <limits>
#include <map>
#include <set>

namespace hscot {
namespace {

// A TOML table read strictly: every key must be one of `known`, and reads check types.
class Section {
 public:
  Section(const toml::table* table, std::string name, std::string source, std::set<std::string> known)
      : table_(table), name_(std::move(name)), source_(std::move(source)) {
    if (table_ == nullptr) return;
    for (const auto& [key, value] : *table_) {
      const std::string k(key.str());
      if (!known.count(k)) {
        std::string list;
        for (const auto& knownKey : known) list += (list.empty() ? "" : ", ") + knownKey;
        throwInvalid("{}: unknown key '{}' (known: {})", source_, qualified(k), list);
      }
    }
  }

  [[nodiscard]] const toml::node* find(const std::string& key) const {
    return table_ == nullptr ? nullptr : table_->get(key);
  }
  [[nodiscard]] const toml::table* table(const std::string& key) const {
    const toml::node* node = find(key);
    if (node == nullptr) return nullptr;
    if (!node->is_table()) fail(key, "expected a table");
    return node->as_table();
  }
  [[noreturn]] void fail(const std::string& key, const std::string& problem) const {
    throwInvalid("{}: {}: {}", source_, qualified(key), problem);
  }
  [[nodiscard]] std::string qualified(const std::string& key) const { return name_.empty() ? key : name_ + "." + key; }
  [[nodiscard]] const std::string& source() const { return source_; }

  void read(const std::string& key, std::int64_t& out, std::int64_t min, std::int64_t max) const {
    const toml::node* node = find(key);
    if (node == nullptr) return;
    const auto value = node->value_exact<std::int64_t>();
    if (!value) fail(key, fmt::format("expected an integer, got {}", typeName(*node)));
    if (*value < min || *value > max) fail(key, fmt::format("{} is out of range [{}, {}]", *value, min, max));
    out = *value;
  }
  void read(const std::string& key, int& out, int min, int max) const {
    std::int64_t wide = out;
    read(key, wide, min, max);
    out = static_cast<int>(wide);
  }
  void read(const std::string& key, double& out) const {
    const toml::node* node = find(key);
    if (node == nullptr) return;
    const auto value = node->value<double>();  // integers are accepted as numbers
    if (!value || node->is_boolean()) fail(key, fmt::format("expected a number, got {}", typeName(*node)));
    if (std::isnan(*value)) fail(key, "expected a number, got nan");
    out = *value;
  }
  void read(const std::string& key, bool& out) const {
    const toml::node* node = find(key);
    if (node == nullptr) return;
    const auto value = node->value_exact<bool>();
    if (!value) fail(key, fmt::format("expected true or false, got {}", typeName(*node)));
    out = *value;
  }
  void read(const std::string& key, std::string& out) const {
    const toml::node* node = find(key);
    if (node == nullptr) return;
    const auto value = node->value_exact<std::string>();
    if (!value) fail(key, fmt::format("expected a string, got {}", typeName(*node)));
    out = *value;
  }
  template <typename Enum>
  void readChoice(const std::string& key, Enum& out, const std::map<std::string, Enum>& choices) const {
    std::string text;
    read(key, text);
    if (text.empty() && find(key) == nullptr) return;
    const auto it = choices.find(text);
    if (it == choices.end()) {
      std::string list;
      for (const auto& [name, value] : choices) list += (list.empty() ? "\"" : ", \"") + name + "\"";
      fail(key, fmt::format("unknown value \"{}\" (expected one of {})", text, list));
    }
    out = it->second;
  }

 private:
  static std::string typeName(const toml::node& node) {
    switch (node.type()) {
      case toml::node_type::string: return "a string";
      case toml::node_type::integer: return "an integer";
      case toml::node_type::floating_point: return "a floating-point number";
      case toml::node_type::boolean: return "a boolean";
      case toml::node_type::array: return "an array";
      case toml::node_type::table: return "a table";
      default: return "a date or time";
    }
  }

  const toml::table* table_;
  std::string name_;
  std::string source_;
};

}  // namespace

FeedbackConfig parseFeedbackConfig(std::string_view text, std::string_view source) {
  toml::table root;
  try {
    root = toml::parse(text, source);
  } catch (const toml::parse_error& error) {
    const auto& where = error.source().begin;
    throwInvalid("{}:{}:{}: invalid TOML: {}", source, where.line, where.column, error.description());
  }
  const std::string src(source);
  FeedbackConfig config;
  const Section top(&root, "", src, {"environment", "feedback", "run"});

  const Section environment(top.table("environment"), "environment", src, {"family", "seed", "heldout_fraction"});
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
  environment.read("heldout_fraction", config.heldoutFraction);
  if (!(config.heldoutFraction >= 0.0 && config.heldoutFraction < 1.0))
    environment.fail("heldout_fraction", fmt::format("{} is not in [0, 1)", config.heldoutFraction));

  FeedbackSettings& fb = config.feedback;
  const Section feedback(top.table("feedback"), "feedback", src,
                         {"modalities", "trajs_per_state", "max_horizon", "total_budget", "correction_trials",
                          "demonstration", "estop", "beta"});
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

  const Section estop(feedback.table("estop"), "feedback.estop", src, {"halt", "rule"});
  estop.readChoice("halt", fb.estopHalt,
                   std::map<std::string, EStopHalt>{{"stay", EStopHalt::Stay}, {"truncate", EStopHalt::Truncate}});
  estop.readChoice("rule", fb.estopRule,
                   std::map<std::string, EStopRule>{{"best-halted-return", EStopRule::BestHaltedReturn},
                                                    {"reference", EStopRule::Reference}});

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
    throwInvalid("{}: {}", source, error.what());
  }
  return config;
}

FeedbackConfig readFeedbackConfig(const std::filesystem::path& path) {
  return parseFeedbackConfig(readTextFile(path), path.string());
}

}  // namespace hscot
