#pragma once
// Drawing figures with the project's pure-Python plotting modules (python/hscot/plots/*.py, matplotlib).
//
// runPlotScript("analysis", {"two-mdp", "OUT"}) runs
//     /usr/bin/python3 -m hscot.plots.analysis two-mdp OUT
// with PYTHONPATH set to the project's python/ folder (the compile-time default, overridden by the environment
// variable HSCOT_PYTHON_DIR, overridden by PlotScriptOptions::pythonDir) and MPLBACKEND=Agg. Debian's interpreter is
// used explicitly because the python3 first on PATH may be another one without numpy. Figures are optional: a
// missing interpreter, missing matplotlib/numpy or a failing script is reported in one line, never thrown.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace hscot {

struct PlotScriptOptions {
  std::string interpreter = "/usr/bin/python3";
  std::filesystem::path pythonDir;  ///< empty: HSCOT_PYTHON_DIR, else the source tree's python/ folder
};

struct PlotScriptResult {
  bool drawn = false;   ///< the script ran and exited 0
  std::string message;  ///< one line: "drew ..." or why the figures were skipped
};

/// The folder put on PYTHONPATH (see above).
[[nodiscard]] std::filesystem::path plotPythonDir(const PlotScriptOptions& options = {});

/// Runs `python -m hscot.plots.<module> args...` (see above). Throws std::invalid_argument for an empty or
/// malformed module name.
[[nodiscard]] PlotScriptResult runPlotScript(std::string_view module, const std::vector<std::string>& args,
                                             const PlotScriptOptions& options = {});

}  // namespace hscot
