#pragma once
// The COIN-OR CLP backend of the LP facade (lp/LpSolver.hpp), the library's default (lp/LpBackends.hpp).
//
// One ClpSimplex model per solver object: when a problem has the same variables and starts with the rows of the
// previous one, only the differences (new rows, bounds, objective) are passed to CLP and the last basis is the warm
// start; otherwise the model is reloaded. CLP's log is off. The first call tunes glibc malloc for the whole process
// (mmap threshold 32 MB, trim threshold 64 MB, top pad 16 MB): without it every CLP solve page-faults its
// factorization arrays back in, which made LP-heavy code 3× slower (src/lp/ClpSolver.cpp).

#include "hscot/lp/LpSolver.hpp"

#include <memory>

namespace hscot {

[[nodiscard]] std::unique_ptr<LpSolver> makeClpSolver();

}  // namespace hscot
