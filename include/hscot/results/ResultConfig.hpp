#pragma once
// The configuration of the cell a result file records (a `seed_<S>.json` of `hscot run`): its "config" echo turned
// back into the TOML it stands for and read by the cell reader, so that a result can be recomputed or analysed again
// (`hscot analyze blind-spots RESULT`). The echo uses the reader's key names (CellConfig.hpp, FeedbackConfig.hpp);
// the family comes from its record ({"name", "kind", "seed", "parameters", "true_reward"}: family = kind, name = the
// record's name, every parameter set). A family built in memory (Python) and a family read from files are made again
// from the members their record holds (env/FamilyKind.hpp familyMembersJson; a files family's files are not read, so
// its result is read from any working directory and after its files moved) and given to the config
// (FeedbackConfig::given). A files record without members resolves its paths against `folder` (the working directory
// when empty).
//
// The rebuilt config's hash (results/CellResultJson.hpp cellConfigHash) must equal the file's "config_hash": anything
// else means the file was written by another version of hscot or edited, and is an error naming the file.

#include "hscot/config/CellConfig.hpp"

#include <nlohmann/json_fwd.hpp>

#include <filesystem>
#include <string_view>

namespace hscot {

/// The cell config of a parsed result file. Throws std::invalid_argument "<source>: <problem>".
[[nodiscard]] CellConfig cellConfigFromResult(const nlohmann::json& result, std::string_view source,
                                              const std::filesystem::path& folder = {});

}  // namespace hscot
