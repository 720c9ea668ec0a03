#include "hscot/teaching/UniformTeacher.hpp"

#include "hscot/core/Error.hpp"
#include "hscot/teaching/TeacherRegistry.hpp"

#include <algorithm>
#include <array>

namespace hscot {

TeachingSet teachUniform(const CandidateAtoms& candidates, std::size_t count, Rng& rng) {
  // Offsets of each environment's block in the flattened list.
  std::vector<std::size_t> offset(candidates.environments.size() + 1, 0);
  for (std::size_t k = 0; k < candidates.environments.size(); ++k)
    offset[k + 1] = offset[k] + candidates.environments[k].atoms.size();
  const std::size_t total = offset.back();
  if (count > total) throwInvalid("uniform teaching: {} atoms requested, only {} candidates", count, total);

  TeachingSet set;
  for (const std::size_t flat : rng.sampleWithoutReplacement(total, count)) {
    const auto k = static_cast<std::size_t>(std::upper_bound(offset.begin(), offset.end(), flat) - offset.begin()) - 1;
    set.atoms.push_back({static_cast<int>(k), static_cast<int>(flat - offset[k])});
  }
  set.selectedEnvironments = environmentsUsed(set);
  return set;
}

namespace {

/// The options of a repeated baseline (both uniform teachers).
constexpr std::array<TeacherOption, 1> kRepeatedOptions{{
    {.name = "uniform_trials",
     .field = &TeacherOptions::uniformTrials,
     .doc = "R, the trials of a repeated baseline (trial t of `uniform`: stream `uniform/t`)",
     .min = inclusive(1.0),
     .max = inclusive(1'000'000.0),
     .echo = OptionEcho::Always},
}};

}  // namespace

TeacherEntry uniformTeacher() {
  return {.name = "uniform",
          .label = "Uniform",
          .description = "as many atoms as HSCOT chose, uniformly from every training environment, R trials",
          .repeated = true,
          .sizedBy = "hscot",
          .options = kRepeatedOptions,
          .teach = [](const TeacherInput& in) {
            Rng rng = Rng(in.seed).child("uniform", {static_cast<std::uint64_t>(in.trial)});
            TeacherOutput out;
            out.teaching = teachUniform(in.candidates, in.atomCount, rng);
            return out;
          }};
}

TeacherEntry uniformKFoldTeacher() {
  return {.name = "uniform-kfold",
          .label = "Uniform (k-fold size)",
          .description = "as many atoms as k-fold HSCOT chose, uniformly, R trials",
          .repeated = true,
          .sizedBy = "hscot-kfold",
          .options = kRepeatedOptions,
          .teach = [](const TeacherInput& in) {
            Rng rng = Rng(in.seed).child("uniform-kfold", {static_cast<std::uint64_t>(in.trial)});
            TeacherOutput out;
            out.teaching = teachUniform(in.candidates, in.atomCount, rng);
            return out;
          }};
}

}  // namespace hscot
