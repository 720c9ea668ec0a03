#include "hscot/learning/LearnerRegistry.hpp"

#include "hscot/core/Error.hpp"
#include "hscot/core/NamedEntries.hpp"
#include "hscot/learning/BayesianLearner.hpp"
#include "hscot/learning/SoftMarginLearner.hpp"

#include <array>
#include <vector>

namespace hscot {
namespace {

/// The learners, the default first (each entry is defined in its learner's source file).
constexpr std::array kLearners{&maxMarginLearner, &softMarginLearner, &bayesianLearner, &referenceMeanMarginLearner,
                               &referenceMaximinLearner};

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

}  // namespace hscot
