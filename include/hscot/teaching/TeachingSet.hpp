#pragma once
// TeachingSet: what a teacher chooses — an ordered list of candidate atoms (paper §5: D ⊆ 𝒳, each x = (k, f, c)),
// with the provenance a researcher needs to see why.
//
// Every teacher (Hscot.hpp, ImplicationHscot.hpp, UniformTeacher.hpp, Scot.hpp) takes the candidate atoms of the
// training environments (feedback/CandidateGenerator.hpp) and, where it needs it, the constraint universe
// (constraints/Universe.hpp), and returns a TeachingSet. An atom is named by (environment, atom): the position of its
// environment in CandidateAtoms::environments and its index in that environment's atom list.

#include "hscot/core/Types.hpp"
#include "hscot/feedback/CandidateGenerator.hpp"

#include <string>
#include <vector>

namespace hscot {

struct ChosenAtom {
  int environment = 0;  ///< index into CandidateAtoms::environments (a training environment)
  int atom = 0;         ///< index into that environment's atoms
  bool operator==(const ChosenAtom&) const = default;
  auto operator<=>(const ChosenAtom&) const = default;
};

struct TeachingSet {
  std::vector<ChosenAtom> atoms;             ///< in the order chosen
  std::vector<int> selectedEnvironments;     ///< HSCOT stage 1 (selection order); otherwise the environments used
  std::vector<int> uncoveredElements;        ///< elements of the teacher's target it could not cover (ascending)
  bool complete = true;                      ///< the teacher reached its own goal (full cover of its target)

  [[nodiscard]] std::size_t size() const { return atoms.size(); }
};

/// Distinct environments among the chosen atoms, ascending (the paper's "environments activated").
[[nodiscard]] std::vector<int> environmentsUsed(const TeachingSet& set);

/// The rows of the chosen atoms, unit length, in atom order (each atom's rows in order): |rows| × d.
/// Throws std::invalid_argument for an atom index outside the candidates.
[[nodiscard]] Matrix teachingRows(const TeachingSet& set, const CandidateAtoms& candidates, int dimension);

/// The atom itself (checked access).
[[nodiscard]] const Atom& atomOf(const CandidateAtoms& candidates, const ChosenAtom& chosen);

}  // namespace hscot
