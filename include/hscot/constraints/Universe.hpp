#pragma once
// The constraint universe (paper §5.2): U = the non-redundant rows of the union of every candidate atom's rows
// over all training environments and requested modalities; U_k = the elements of U that environment k's atoms
// produce; and, for every atom, the elements its rows produce.
//
// Construction:
//   1. every row of every atom goes into one ConstraintSet (unit length, provenance (k, modality, atom, row));
//      zero rows are dropped and counted;
//   2. rows are deduplicated by canonical direction key (CanonicalKey.hpp; v and −v stay apart, unless `sign` is
//      KeySign::MergeOpposite, the authors' key kept for reproduction: then the first of v and −v stands for both);
//   3. the distinct rows go through redundancy removal (Redundancy.hpp); the kept rows are the elements of U,
//      in ascending row order, each represented by the first row with its direction;
//   4. a row produces element u when its canonical key equals u's key (exact coverage, as in the paper's SCOT
//      coverage). A row can produce no element (it is redundant in the union).
// A row that redundancy removal kept only because an LP failed is an element like the others, and is reported.

#include "hscot/constraints/CanonicalKey.hpp"
#include "hscot/constraints/ConstraintSet.hpp"
#include "hscot/constraints/Redundancy.hpp"
#include "hscot/feedback/CandidateGenerator.hpp"
#include "hscot/lp/LpSolver.hpp"

#include <array>
#include <vector>

namespace hscot {

/// raw → deduplicated → non-redundant row counts of one modality (or of everything).
struct UniverseCounts {
  std::size_t rawRows = 0;           ///< rows emitted by atoms
  std::size_t zeroRows = 0;          ///< dropped as (numerically) zero
  std::size_t distinctRows = 0;      ///< distinct canonical directions among the non-zero rows
  std::size_t nonRedundantRows = 0;  ///< non-redundant rows of this modality's rows alone
  std::size_t universeElements = 0;  ///< elements of U that this modality's rows produce
};

struct ConstraintUniverse {
  ConstraintSet rows;                   ///< every non-zero row of every atom, unit length, with provenance
  std::vector<std::size_t> elements;    ///< U: per element, the index (into rows) of its representative row
  std::vector<int> elementOfRow;        ///< per row: the element with the same canonical key, or −1
  std::vector<std::vector<int>> environmentElements;        ///< U_k per training environment, ascending
  std::vector<std::vector<std::vector<int>>> atomElements;  ///< [k][atom]: the elements the atom produces, ascending
  PerModality<UniverseCounts> perModality{};
  UniverseCounts total;
  RedundancyResult redundancy;  ///< of the union's distinct rows (indices there are into the distinct rows)
  std::vector<std::size_t> keptBecauseLpFailed;  ///< elements (indices into `elements`) kept only because an LP failed

  explicit ConstraintUniverse(int dimension) : rows(dimension) {}
  [[nodiscard]] std::size_t size() const { return elements.size(); }
  /// |U| × d: the unit rows of the elements.
  [[nodiscard]] Matrix elementRows() const;
};

/// Builds U from the candidates of every training environment. Throws std::invalid_argument when an atom's row has
/// the wrong dimension or a non-finite entry.
[[nodiscard]] ConstraintUniverse buildConstraintUniverse(const CandidateAtoms& candidates, int dimension,
                                                         LpSolver& solver, KeySign sign = KeySign::Signed);

}  // namespace hscot
