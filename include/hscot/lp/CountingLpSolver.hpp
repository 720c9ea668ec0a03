#pragma once
// CountingLpSolver: an LpSolver that forwards to another and counts the solves (for the "LPs solved" figures of the
// algorithms that report them).

#include "hscot/lp/LpSolver.hpp"

#include <cstddef>

namespace hscot {

class CountingLpSolver final : public LpSolver {
 public:
  explicit CountingLpSolver(LpSolver& inner) : inner_(inner) {}
  [[nodiscard]] LpResult solve(const LpProblem& problem) override {
    ++count_;
    return inner_.solve(problem);
  }
  void reset() override { inner_.reset(); }
  [[nodiscard]] std::size_t count() const { return count_; }

 private:
  LpSolver& inner_;
  std::size_t count_ = 0;
};

}  // namespace hscot
