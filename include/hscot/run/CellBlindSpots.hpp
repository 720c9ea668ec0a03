#pragma once
// Blind spots of one experiment cell, after it has run (`hscot analyze blind-spots RESULT_OR_CONFIG`, docs/analysis.md): for every
// constraint set the cell builds, the directions of w it leaves open (constraints/BlindSpots.hpp) and the held-out
// regret the most ambiguous consistent rewards cause.
//
// The sets, one row each:
//   candidates  the candidate rows of one modality in one training environment (and of all its modalities)
//   U_k         the universe elements that training environment k's atoms cover
//   U           the whole universe
//   teaching    each method's teaching set D (a repeated teacher: each trial, "uniform#t")
// Regret of an ambiguity: each extreme consistent reward w of the set (BlindSpots::extremes) is evaluated as a
// learned reward on the held-out environments (evaluation/Regret.hpp, the cell's evaluation options); the row reports
// the regret of the largest-angle extreme and the largest regret over all extremes, with that reward. They are what a
// learner that returns a consistent but wrong reward costs: lower bounds on the worst case over the whole cone.

#include "hscot/constraints/BlindSpots.hpp"
#include "hscot/run/CellRun.hpp"

#include <string>
#include <vector>

namespace hscot {

struct BlindSpotRow {
  std::string set;       ///< "candidates", "U_k", "U", "teaching"
  std::string modality;  ///< a modality's name, or "all"
  int environment = -1;  ///< family index, −1 for sets over every environment
  std::string method;    ///< teaching sets: the method ("uniform#3" for a trial); otherwise empty
  BlindSpots spots;
  double largestRegret = 0.0;  ///< held-out regret of the largest-angle extreme (0 when none moves)
  double worstRegret = 0.0;    ///< the largest held-out regret over the extremes
  Vector worstReward;          ///< that extreme (empty when none moves)
};

struct BlindSpotAnalysis {
  std::string cell;
  std::uint64_t seed = 0;
  Vector trueReward;
  std::vector<BlindSpotRow> rows;  ///< candidates (by environment, then modality), U_k, U, teaching
};

struct BlindSpotOptions {
  bool candidates = true;  ///< include the per-environment candidate sets
  unsigned threads = 0;    ///< for the regret evaluations (0: every core); the result does not depend on it
};

/// The blind spots of a cell that has run (runCell).
[[nodiscard]] BlindSpotAnalysis analyzeCellBlindSpots(const CellResult& cell, const BlindSpotOptions& options = {});

}  // namespace hscot
