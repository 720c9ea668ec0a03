#include "hscot/learning/LearnerRegistry.hpp"

#include "hscot/core/Error.hpp"
#include "hscot/core/NamedEntries.hpp"
#include "hscot/learning/BayesianLearner.hpp"
#include "hscot/learning/RobustEmLearner.hpp"
#include "hscot/learning/SoftMarginLearner.hpp"

#include <array>
#include <stdexcept>
#include <string>
#include <vector>

namespace hscot {
namespace {

/// The learners, the default first (each entry is defined in its learner's source file).
constexpr std::array kLearners{&maxMarginLearner, &softMarginLearner, &bayesianLearner, &referenceMeanMarginLearner,
                               &referenceMaximinLearner, &robustEmLearner};

/// Every learner once, in the order their options are collected: the order of the config echo, which result files
/// record and config_hash hashes. The echo has always begun with the reference objectives' options, so they come
/// first; a new learner goes at the end.
constexpr std::array<std::string_view, kLearners.size()> kOptionOrder{
    "reference-mean-margin", "reference-maximin", "max-margin", "soft-margin", "bayesian", "robust-em"};

OptionList<LearnerOptions> collectLearnerOptions() {
  std::vector<OptionOwner<LearnerOptions>> owners;
  for (const std::string_view name : kOptionOrder) {
    const LearnerEntry& learner = learnerNamed(name);
    for (const OptionOwner<LearnerOptions>& earlier : owners)
      if (earlier.name == name) throw std::logic_error("kOptionOrder lists " + std::string(name) + " twice");
    owners.push_back({learner.name, learner.options});
  }
  return collectOptions<LearnerOptions>(owners);
}

}  // namespace

std::span<const LearnerEntry> learnerRegistry() {
  static const std::vector<LearnerEntry> entries = makeEntries<LearnerEntry>(kLearners);
  return entries;
}

const LearnerEntry* findLearner(std::string_view name) { return findNamed(learnerRegistry(), name); }

const LearnerEntry& learnerNamed(std::string_view name) {
  const LearnerEntry* entry = findLearner(name);
  if (entry == nullptr) throwInvalid("unknown learner \"{}\" (known: {})", name, learnerNames());
  return *entry;
}

std::string learnerNames() { return joinNames(learnerRegistry()); }

const OptionList<LearnerOptions>& learnerOptions() {
  static const OptionList<LearnerOptions> options = collectLearnerOptions();
  return options;
}

}  // namespace hscot
