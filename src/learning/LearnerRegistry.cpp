#include "hscot/learning/LearnerRegistry.hpp"

#include "hscot/core/Error.hpp"

#include <array>
#include <vector>

namespace hscot {
namespace {

/// The learners, the default first (each entry is defined in its learner's source file).
constexpr std::array kLearners{&maxMarginLearner, &referenceMeanMarginLearner, &referenceMaximinLearner};

const std::vector<LearnerEntry>& entries() {
  static const std::vector<LearnerEntry> all = [] {
    std::vector<LearnerEntry> out;
    for (const auto entry : kLearners) out.push_back(entry());
    return out;
  }();
  return all;
}

}  // namespace

std::span<const LearnerEntry> learnerRegistry() { return entries(); }

const LearnerEntry* findLearner(std::string_view name) {
  for (const LearnerEntry& entry : entries())
    if (entry.name == name) return &entry;
  return nullptr;
}

const LearnerEntry& learnerNamed(std::string_view name) {
  const LearnerEntry* entry = findLearner(name);
  if (entry == nullptr) throwInvalid("unknown learner \"{}\" (known: {})", name, learnerNames());
  return *entry;
}

std::string learnerNames() {
  std::string names;
  for (const LearnerEntry& entry : entries()) names += (names.empty() ? "" : ", ") + std::string(entry.name);
  return names;
}

}  // namespace hscot
