#pragma once
// The LP backends by name, and the default one that every algorithm of the library uses.
//
// makeDefaultLpSolver() makes the backend named by the HSCOT_LP_BACKEND environment variable when it is set, else
// the build's default (the CMake option HSCOT_LP_BACKEND, "clp"). makeLpSolver(name) makes a named one. Adding a
// backend is its own source file (the only one that includes the solver's headers; see src/lp/ClpSolver.cpp) plus
// one entry in kLpBackends (src/lp/LpBackends.cpp), and its library in src/CMakeLists.txt.

#include "hscot/lp/LpSolver.hpp"

#include <memory>
#include <span>
#include <string>
#include <string_view>

namespace hscot {

struct LpBackend {
  std::string_view name;         ///< e.g. "clp"
  std::string_view description;  ///< one line, for `hscot --version` and error messages
  std::unique_ptr<LpSolver> (*make)();
};

/// Every backend this build has, the default first.
[[nodiscard]] std::span<const LpBackend> lpBackends();

/// The backend called `name`. Throws std::invalid_argument naming it and the known ones.
[[nodiscard]] std::unique_ptr<LpSolver> makeLpSolver(std::string_view name);

/// The name makeDefaultLpSolver() uses: $HSCOT_LP_BACKEND when set and non-empty, else the build's default.
[[nodiscard]] std::string defaultLpBackendName();

/// A solver of the default backend (see the header comment). Throws std::invalid_argument when $HSCOT_LP_BACKEND
/// names no backend.
[[nodiscard]] std::unique_ptr<LpSolver> makeDefaultLpSolver();

}  // namespace hscot
