#pragma once
// Exporting a teaching set as questions for people (`hscot queries export`, docs/queries.md).
//
// Each atom of the chosen teaching set D becomes a query of its modality in its training environment, with the
// designed answer the (simulated) teacher gave:
//   demonstration  one query per demonstrated (s, a*): "what would you do at s?", designed answer a*
//   comparison     τ+ and τ− shown as A and B in an order drawn from Rng(seed).child("query-order", {i}) (so the
//                  preferred one is not always A), designed answer its label (or "equal")
//   estop          the rollout, designed answer the halt time t
//   correction     the rollout, designed answer the corrected trajectory
// Queries are numbered q01, q02, ... in D's order. Method "candidates" exports every candidate atom instead (the
// question pool of `hscot queries next`, written as candidates.json beside an empty queries.json).
//
// The folder: queries.json, design.json, index.html (queries/QueryPage.hpp), pictures/<id>.png and .svg drawn by
// python/hscot/plots/queries.py (optional like every figure: a missing matplotlib is reported, not fatal). Every file
// is checked before any is written; the three files are written atomically.

#include "hscot/queries/Query.hpp"
#include "hscot/run/CellRun.hpp"

#include <filesystem>
#include <optional>
#include <string>

namespace hscot {

struct QueryExport {
  QuerySet queries;       ///< the questions (for "candidates": every candidate; queries.json stays empty)
  QueryDesign design;
  bool candidatePool = false;  ///< method "candidates": written as candidates.json
};

/// The queries of `method`'s teaching set in a cell that ran it (`run`: the trial of a repeated teacher).
/// `source` describes where the cell came from (recorded in queries.json). Throws std::invalid_argument for a method
/// the cell did not run, a run out of range, or environments without state labels.
[[nodiscard]] QueryExport exportQueries(const CellResult& cell, const std::string& method, std::size_t run,
                                        const nlohmann::ordered_json& source);

struct QueryFolderOptions {
  bool pictures = true;  ///< draw pictures/ with the Python module
};

/// Writes the folder (see above); returns one line per step done ("wrote ...", "drew ..." or why not). A folder that
/// exists must be empty or an earlier export (it has queries.json); anything else is an error and nothing is
/// written.
std::vector<std::string> writeQueryFolder(const QueryExport& exported, const std::filesystem::path& folder,
                                          const QueryFolderOptions& options = {});

/// Writes queries.json, index.html and the pictures for `set` into an existing folder (the batch of `queries
/// next`), atomically per file.
std::vector<std::string> writeQueryPage(const QuerySet& set, const std::filesystem::path& folder,
                                        const QueryFolderOptions& options = {});

/// `hscot queries export INPUT --method M --out DIR` as a library call: INPUT is a result file (its cell rebuilt, run
/// again and checked against the file: results/CellInputs.hpp) or a config (one cell, chosen by `cell` and `seed`
/// when it has several). Returns writeQueryFolder's lines.
struct QueryExportRequest {
  std::string input;
  std::string method = "hscot";
  std::size_t run = 0;
  std::string cell;                  ///< configs only
  std::optional<std::uint64_t> seed;  ///< configs only
  std::filesystem::path out;
  unsigned threads = 0;
  bool pictures = true;
  CostLimits limits;  ///< what the cell's run may use (config/CostEstimate.hpp)
};
std::vector<std::string> exportQueryFolder(const QueryExportRequest& request);

/// The same for a cell config given in memory (Python's config dicts): the cell is run, then exported.
std::vector<std::string> exportQueryFolder(const CellConfig& config, const std::string& method, std::size_t run,
                                           const std::filesystem::path& out, bool pictures);

/// Reads a folder's queries.json (and its candidates.json when `candidates`).
[[nodiscard]] QuerySet readQuerySet(const std::filesystem::path& file);

}  // namespace hscot
