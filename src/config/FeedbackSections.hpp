#pragma once
// The [environment], [feedback] and [run] tables of a config (docs/configs.md), shared by the feedback config and the
// experiment-cell config (private to the library).

#include "TomlSection.hpp"
#include "hscot/config/FeedbackConfig.hpp"

namespace hscot {

/// Reads the three tables below `top` into `config` (keys absent keep their values) and validates the feedback
/// settings; relative environment.paths are resolved against `folder`. Throws std::invalid_argument naming the
/// source and the key.
void readFeedbackSections(const config::Section& top, FeedbackConfig& config, const std::filesystem::path& folder);

}  // namespace hscot
