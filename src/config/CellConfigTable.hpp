#pragma once
// Reading a cell config from a parsed TOML table (private to the library): shared by the cell and the sweep readers.

#include "hscot/config/CellConfig.hpp"

#include <toml++/toml.h>

#include <filesystem>
#include <string>

namespace hscot {

/// The cell config in `root` (see CellConfig.hpp). With allowSweep, a top-level [sweep] table is accepted (and
/// ignored here: SweepConfig reads it). `folder` resolves relative environment.paths; `options` are the options of
/// [teaching] and [learner]. Throws std::invalid_argument naming `source` and the key.
[[nodiscard]] CellConfig parseCellConfigTable(const toml::table& root, const std::string& source, bool allowSweep,
                                              const std::filesystem::path& folder,
                                              const CellOptionLists& options = registryOptionLists());

}  // namespace hscot
