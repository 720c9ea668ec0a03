#pragma once
// Uniform teaching, the paper's baseline (docs/reference-behaviour.md §8): `count` atoms drawn uniformly without
// replacement from the candidates of every training environment together (flattened environment-major, atoms in
// generation order), in draw order. The paper matches `count` to the number of atoms HSCOT chose and repeats R = 10
// trials, trial t drawing from Rng(seed).child("uniform", {t}) (the authors' code seeds trial t with seed + t,
// docs/reference-behaviour.md §8.1).

#include "hscot/core/Rng.hpp"
#include "hscot/teaching/TeachingSet.hpp"

namespace hscot {

/// Throws std::invalid_argument when count exceeds the number of candidate atoms.
[[nodiscard]] TeachingSet teachUniform(const CandidateAtoms& candidates, std::size_t count, Rng& rng);

struct TeacherEntry;
/// "uniform" in the teacher registry (teaching/TeacherRegistry.hpp): |D_HSCOT| atoms, trial t from
/// Rng(seed).child("uniform", {t}).
[[nodiscard]] TeacherEntry uniformTeacher();
/// "uniform-kfold": as many atoms as "hscot-kfold" chose, trial t from Rng(seed).child("uniform-kfold", {t}).
[[nodiscard]] TeacherEntry uniformKFoldTeacher();

}  // namespace hscot
