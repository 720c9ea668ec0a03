#pragma once
// The cells a command names: a result file (`<cell>/seed_<S>.json`), whose cell is rebuilt from its config echo
// (results/ResultConfig.hpp), run again and required to teach exactly the atoms the file records; or a config
// (.toml; a sweep: its cells, optionally one cell name and some seeds).

#include "hscot/config/CellConfig.hpp"
#include "hscot/run/CellRun.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace hscot {

/// The cells of a config, optionally only those called `cell` with a seed in `seeds` (empty: all). Throws
/// std::invalid_argument "<what>: ..." naming the config's cells when none is selected.
[[nodiscard]] std::vector<CellConfig> selectConfigCells(const std::filesystem::path& config, const std::string& cell,
                                                        const std::vector<std::uint64_t>& seeds,
                                                        std::string_view what);

/// The cell of a parsed result file, run again with `threads` within `limits`; throws when it teaches other atoms than
/// the file records (another build of hscot, or an edited file).
[[nodiscard]] CellResult rerunResultCell(const nlohmann::json& result, const std::string& source, unsigned threads,
                                         const CostLimits& limits = {});

}  // namespace hscot
