#pragma once
// Internal to src/feedback: returns as a teacher model judges them (feedback/TeacherModel.hpp), and the provenance
// every generator stamps on its atoms.

#include "FeatureSum.hpp"
#include "hscot/core/Types.hpp"
#include "hscot/feedback/Atom.hpp"
#include "hscot/mdp/Mdp.hpp"

#include <cstddef>
#include <span>

namespace hscot::detail {

/// Σ_{t<L} γ^t w·φ(s_{t+1}) of a state sequence s_0..s_L, with the given γ (a myopic teacher's γ').
inline double discountedReturn(const Mdp& mdp, std::span<const StateId> states, const Vector& w, double gamma) {
  const auto d = static_cast<std::size_t>(mdp.featureDim());
  double total = 0.0;
  double discount = 1.0;
  for (std::size_t t = 1; t < states.size(); ++t, discount *= gamma)
    total += discount * orderedDot(w, mdp.features().data() + static_cast<std::size_t>(states[t]) * d);
  return total;
}

/// Records who answered and how (Atom::teacher, Atom::answer).
inline void stampTeacher(Atom& atom, const TeacherModel& teacher, TeacherAnswer answer) {
  atom.teacher = teacher;
  atom.answer = answer;
}

}  // namespace hscot::detail
