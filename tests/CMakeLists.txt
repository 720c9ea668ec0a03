find_package(GTest REQUIRED)
include(GoogleTest)

# Test-only oracles, never linked into the library: GLPK (GPL-3) as a second LP backend, cddlib (GPL-2, exact GMP
# arithmetic) for redundancy removal.
find_path(GLPK_INCLUDE_DIR glpk.h REQUIRED)
find_library(GLPK_LIBRARY glpk REQUIRED)
pkg_check_modules(CDD REQUIRED IMPORTED_TARGET cddlib)

# One unit-test executable: every tests/<stage>/*.cpp (<Concept>Test.cpp files and their test-only support code).
file(GLOB HSCOT_UNIT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp)
add_executable(hscot_tests ${HSCOT_UNIT_TEST_SOURCES})
target_include_directories(hscot_tests SYSTEM PRIVATE ${GLPK_INCLUDE_DIR})
target_include_directories(hscot_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(hscot_tests PRIVATE HSCOT_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                               HSCOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(hscot_tests PRIVATE hscot::hscot GTest::gtest_main ${GLPK_LIBRARY} PkgConfig::CDD)
hscot_set_warnings(hscot_tests)
gtest_discover_tests(hscot_tests DISCOVERY_TIMEOUT 60)

# End-to-end tests of the CLI binary.
foreach(cli_case help env-list env-show export-import solve demo-determinism feedback run sweep-kill shard slurm bad-input
                 analyze)
  add_test(NAME cli.${cli_case} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_test.sh $<TARGET_FILE:hscot_cli> ${cli_case})
endforeach()

# A sweep as a job array on a real one-node Slurm cluster started on localhost (skipped, exit 77, when it cannot run:
# not root, Slurm or munge missing). Not under the sanitizers: the array tasks would run the instrumented binary.
if(NOT HSCOT_SANITIZE)
  add_test(NAME cluster.slurm COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cluster/slurm_test.sh $<TARGET_FILE:hscot_cli>
                                      ${CMAKE_CURRENT_SOURCE_DIR}/cluster/sweep.toml)
  set_tests_properties(cluster.slurm PROPERTIES SKIP_RETURN_CODE 77 RUN_SERIAL TRUE TIMEOUT 420)
endif()

# The benchmark binary runs (timings are measured with it directly, not here; see docs/performance.md).
if(TARGET hscot_bench)
  add_test(NAME bench.smoke COMMAND hscot_bench --benchmark_filter=LavaWorldFamily --benchmark_min_time=0.01)
endif()

# The Python module's tests (when it is built).
if(HSCOT_BUILD_PYTHON)
  add_subdirectory(python)
endif()
