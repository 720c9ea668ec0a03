cmake_minimum_required(VERSION 3.25)
project(hscot VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Machine teaching of reward functions across many environments and feedback modalities")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(HSCOT_BUILD_TESTS "Build the unit and CLI tests" ON)
option(HSCOT_BUILD_BENCH "Build the benchmarks (needs Google Benchmark)" ON)
option(HSCOT_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(HSCOT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# The coverage-guided fuzzers of fuzz/ (libFuzzer; needs clang): every target compiles with -fsanitize=fuzzer-no-link
# and the fuzz targets link libFuzzer. Without it, the fuzz targets are built with a replay main (fuzz/ReplayMain.cpp)
# that runs their corpora once, as regression tests.
option(HSCOT_BUILD_FUZZERS "Build the libFuzzer fuzz targets of fuzz/ (clang only)" OFF)
# The Python module needs pybind11 (pybind11-dev) and Debian's Python (python3-dev); it is built by default when they
# are present, except in sanitizer builds (an instrumented extension cannot be loaded into a plain interpreter).
set(HSCOT_PYTHON_DEFAULT ON)
if(HSCOT_SANITIZE)
  set(HSCOT_PYTHON_DEFAULT OFF)
endif()
option(HSCOT_BUILD_PYTHON "Build the Python module hscot (pybind11)" ${HSCOT_PYTHON_DEFAULT})

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

include(cmake/HscotWarnings.cmake)
include(cmake/HscotBuildSpeed.cmake)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CLP REQUIRED IMPORTED_TARGET clp)  # COIN-OR CLP (EPL): the LP solver the library ships
# The study server (src/study/, `hscot queries serve`): Debian's cpp-httplib (a compiled library) and SQLite.
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
pkg_check_modules(SQLITE3 REQUIRED IMPORTED_TARGET sqlite3)

add_subdirectory(src)
add_subdirectory(apps/hscot)

if(HSCOT_BUILD_PYTHON)
  # Debian's interpreter, which sees Debian's numpy (the first python3 on PATH may be another one).
  if(NOT Python_EXECUTABLE)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 2.10 CONFIG QUIET)
  if(pybind11_FOUND)
    add_subdirectory(bindings)
  else()
    message(STATUS "pybind11 not found: the Python module is not built")
    set(HSCOT_BUILD_PYTHON OFF)
  endif()
endif()

if(HSCOT_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  else()
    message(STATUS "Google Benchmark not found: benchmarks are not built")
  endif()
endif()

if(HSCOT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# The fuzz targets: libFuzzer binaries with HSCOT_BUILD_FUZZERS, otherwise replay binaries for the regression tests.
if(HSCOT_BUILD_FUZZERS OR HSCOT_BUILD_TESTS)
  add_subdirectory(fuzz)
endif()
