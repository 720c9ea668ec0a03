// Fuzz target: the text of a run config (docs/configs.md), a sweep or a single cell, parsed and validated by
// parseSweepConfig, and every cell's cost estimate checked against the default limits (config/CostEstimate.hpp); no
// cell is run. Includes resolve against an empty folder, so a relative include finds no file. Bad input is
// std::invalid_argument; anything else that escapes (another exception, a crash, UB, a leak) is a finding, as is an
// estimate that is not a finite non-negative number.
#include "FuzzSupport.hpp"

#include "hscot/config/CostEstimate.hpp"
#include "hscot/config/SweepConfig.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <system_error>

#include <stdlib.h>  // mkdtemp (POSIX)

namespace {

/// A fresh empty folder of this process's (under the temporary folder), made on first use and removed at exit.
class EmptyFolder {
 public:
  EmptyFolder() {
    std::string pattern = (std::filesystem::temp_directory_path() / "hscot-fuzz-toml-XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr)
      throw std::runtime_error("TomlConfigFuzzer: cannot make a temporary folder");
    path_ = pattern;
  }
  EmptyFolder(const EmptyFolder&) = delete;
  EmptyFolder& operator=(const EmptyFolder&) = delete;
  ~EmptyFolder() {
    std::error_code ignored;
    std::filesystem::remove(path_, ignored);
  }
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

const std::filesystem::path& emptyFolder() {
  static const EmptyFolder folder;
  return folder.path();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const hscot::SweepConfig sweep = hscot::parseSweepConfig(hscot::fuzz::inputText(data, size), "fuzz", emptyFolder());
    for (const hscot::CellConfig& cell : sweep.cells) {
      const hscot::CostEstimate estimate = hscot::estimateCellCost(cell);
      for (const double amount : {estimate.memoryBytes(), estimate.workSteps()})
        if (!(std::isfinite(amount) && amount >= 0.0)) hscot::fuzz::finding("TomlConfigFuzzer", "an estimate not finite");
      hscot::requireAffordable(cell);
    }
  } catch (const std::invalid_argument& error) {
    hscot::fuzz::rejected(error);
  }
  return 0;
}
