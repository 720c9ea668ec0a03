#pragma once
// Outcomes of numerical solvers. A solver that did not converge returns a status; it does not throw.

#include <string_view>

namespace hscot {

enum class SolveStatus {
  Converged,       ///< the stopping rule was met
  IterationLimit,  ///< the iteration cap was reached first; the result is the last iterate
};

[[nodiscard]] constexpr std::string_view toString(SolveStatus status) {
  switch (status) {
    case SolveStatus::Converged: return "converged";
    case SolveStatus::IterationLimit: return "iteration-limit";
  }
  return "unknown";
}

}  // namespace hscot
