#include "hscot/lp/LpBackends.hpp"

#include "hscot/core/Error.hpp"
#include "hscot/core/NamedEntries.hpp"
#include "hscot/lp/ClpSolver.hpp"

#include <array>
#include <cstdlib>

#ifndef HSCOT_DEFAULT_LP_BACKEND
#define HSCOT_DEFAULT_LP_BACKEND "clp"
#endif

namespace hscot {
namespace {

constexpr std::array kLpBackends{
    LpBackend{.name = "clp",
              .description = "COIN-OR CLP, dual and primal simplex with warm starts",
              .make = &makeClpSolver},
};

std::string knownBackends() { return joinNames(lpBackends()); }

}  // namespace

std::span<const LpBackend> lpBackends() { return kLpBackends; }

std::unique_ptr<LpSolver> makeLpSolver(std::string_view name) {
  if (const LpBackend* backend = findNamed(lpBackends(), name)) return backend->make();
  throwInvalid("LP backend \"{}\" is not in this build (known: {})", name, knownBackends());
}

std::string defaultLpBackendName() {
  const char* chosen = std::getenv("HSCOT_LP_BACKEND");
  return chosen != nullptr && *chosen != '\0' ? std::string(chosen) : std::string(HSCOT_DEFAULT_LP_BACKEND);
}

std::unique_ptr<LpSolver> makeDefaultLpSolver() {
  const std::string name = defaultLpBackendName();
  if (const LpBackend* backend = findNamed(lpBackends(), name)) return backend->make();
  throwInvalid("HSCOT_LP_BACKEND: \"{}\" is not an LP backend of this build (known: {})", name, knownBackends());
}

}  // namespace hscot
