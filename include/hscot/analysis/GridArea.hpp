#pragma once
// The authors' grid measures of a 2-D feasible region (docs/reference-behaviour.md §11.4), and the exact values they approximate.
//
//   squareGridFraction(V, n)  fraction of the n × n grid x_i = −1 + 2i/(n−1) (i = 0..n−1, numpy's linspace) on
//                             [−1, 1]² with v·w ≥ 0 for every non-zero row; the two-MDP notebook uses n = 400, the
//                             layout sweep n = 300. It estimates the area of C ∩ [−1, 1]² divided by 4.
//   diskGridFraction(V, n)    the same grid restricted to the points with x² + y² ≤ 1 (the budget sweep, n = 200);
//                             it estimates G = the fraction of the unit disk.
// No (non-zero) rows gives 1. Exact counterparts: G from ConeVolume (arcs), and
//   exactSquareFraction(V) = area(C ∩ [−1, 1]²) / 4,
// where a wedge of angles [α, β] covers, on each face of the square, the triangle between the origin and the face:
// on the face x = 1 the part between angles a < b (|a|, |b| ≤ π/4) has area (tan b − tan a)/2; the other faces are
// rotations. The arc is split at the corners (odd multiples of π/4).
#include "hscot/core/Types.hpp"

namespace hscot {

[[nodiscard]] double squareGridFraction(const Matrix& V, int n);
[[nodiscard]] double diskGridFraction(const Matrix& V, int n);
[[nodiscard]] double exactSquareFraction(const Matrix& V);

}  // namespace hscot
