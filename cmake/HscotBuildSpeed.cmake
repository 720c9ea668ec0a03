# Build speed from scratch, which is what CI and a new user's first build pay.
#
# Unity builds (HSCOT_UNITY_BUILD): each target's sources are compiled in batches of 8 files, one compiler run a batch,
# so the templates most files instantiate (Eigen, nlohmann/json, fmt) are compiled once a batch instead of once a file.
# Names that are private to a source file (its anonymous namespace) must therefore be distinct across the files of a
# target: a clash is a compile error, never a silent change. Configure with -DHSCOT_UNITY_BUILD=OFF to build file by
# file (e.g. to see that every file includes what it uses).
option(HSCOT_UNITY_BUILD "Compile each target's sources in batches (faster builds from scratch)" ON)
if(HSCOT_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)
endif()

# hscot_precompile_headers(target [HEADER...]): precompile the heavy third-party headers that most files of a target
# include (Eigen, nlohmann/json, fmt and the standard library, plus the HEADERs given: GoogleTest for the tests,
# pybind11 for the module), once per target instead of once per file. It roughly halves a build from scratch on
# 2 cores (docs/development.md). The precompiled header is added in front of every file of the target, so a missing
# #include of one of these headers goes unnoticed in such a build: configure with -DHSCOT_PRECOMPILED_HEADERS=OFF to
# check the includes.
option(HSCOT_PRECOMPILED_HEADERS "Precompile the heavy third-party headers (faster builds)" ON)

function(hscot_precompile_headers target)
  if(HSCOT_PRECOMPILED_HEADERS)
    target_precompile_headers(${target} PRIVATE
      <Eigen/Dense> <nlohmann/json.hpp> <fmt/format.h>
      <algorithm> <array> <cmath> <cstdint> <filesystem> <functional> <map> <memory> <optional> <set> <span>
      <string> <string_view> <utility> <variant> <vector>
      ${ARGN})
  endif()
endfunction()
