#pragma once
// The [teaching] options a teacher may read (docs/configs.md): each declared once, as an OptionSpec
// (core/OptionTable.hpp) in the table of the teachers that read it (their registry entries,
// teaching/TeacherRegistry.hpp).

#include "hscot/core/OptionTable.hpp"

#include <optional>

namespace hscot {

struct TeacherOptions {
  int uniformTrials = 10;        ///< R, the trials of a repeated teacher (teaching.uniform_trials)
  int coverMultiplicity = 3;     ///< k of a k-fold cover (teaching.cover_multiplicity)
  double supportDegrees = 0.0;   ///< θ of a k-fold cover: an atom attests the elements within θ of ±its rows
  /// teaching.expected_mistake_rate: when set, a cell takes k = coverMultiplicityFor(p, |U|) (teaching/KFoldHscot.hpp)
  /// instead of coverMultiplicity.
  std::optional<double> expectedMistakeRate{};
};

using TeacherOption = OptionSpec<TeacherOptions>;

}  // namespace hscot
