#pragma once
// GlpkSolver: a test-only second backend of the LP facade (GLPK is GPL-3, so it is never linked into the library).
// It builds a fresh GLPK problem per call (no warm start) with GLPK's terminal output off and the same feasibility
// tolerances as CLP (tolerance::kLpFeasibility), so the two backends can be cross-checked on the same problems.

#include "hscot/lp/LpSolver.hpp"

#include <memory>

namespace hscot::testing {

[[nodiscard]] std::unique_ptr<LpSolver> makeGlpkSolver();

}  // namespace hscot::testing
