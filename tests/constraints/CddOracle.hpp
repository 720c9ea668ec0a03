#pragma once
// CddOracle: cddlib's exact (GMP rational) canonical form of a homogeneous cone, as a test oracle.
//
// The H-representation is [0 | V]: rows 0 + v_i·w ≥ 0. dd_MatrixCanonicalize finds the implicit linearities (rows
// that hold with equality on the whole cone), keeps a basis of them as equations and one inequality per facet, and
// marks the rest redundant — all in exact rational arithmetic, so it is independent of any floating-point tolerance.
//
// Linking: the test executable links both libcdd (floating point) and libcddgmp (GMP), which export the same dd_*
// names, and libcddgmp's own internal calls go through its PLT, so a direct call would end up in libcdd. The oracle
// therefore loads libcddgmp into a private link-map namespace (dlmopen(LM_ID_NEWLM)) and calls it only through
// dlsym'd pointers. cddlib keeps global state: calls are serialised by a mutex.

#include <cstddef>
#include <vector>

namespace hscot::testing {

struct CddCanonical {
  std::vector<std::size_t> implicitEqualities;  ///< 0-based rows that are implicit linearities, ascending
  std::vector<std::size_t> redundant;           ///< 0-based rows cddlib removed (its choice among duplicates)
  std::size_t equations = 0;                    ///< linearity rows of the canonical form (= dim span of equalities)
  std::size_t inequalities = 0;                 ///< inequality rows of the canonical form (= number of facets)
};

/// The canonical form of { w : V w ≥ 0 } for small integer rows V (all rows of the same length ≥ 1).
[[nodiscard]] CddCanonical cddCanonicalize(const std::vector<std::vector<long>>& rows);

}  // namespace hscot::testing
