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
# The library's internal headers (src/<stage>/*.hpp, namespace detail), for tests of the pieces they declare.
target_include_directories(hscot_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(hscot_tests PRIVATE HSCOT_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                               HSCOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(hscot_tests PRIVATE hscot::hscot hscot::study GTest::gtest_main ${GLPK_LIBRARY} PkgConfig::CDD)
hscot_set_warnings(hscot_tests)
hscot_precompile_headers(hscot_tests <gtest/gtest.h>)
if(HSCOT_SANITIZE)
  # The test code itself at -O0 (the library under test keeps the preset's -O1): about a third less build time.
  target_compile_options(hscot_tests PRIVATE -O0)
endif()
if(HSCOT_SANITIZE)
  # Sanitized processes are slow to start (about 0.3 s each), so the unit tests run in 12 processes, one per GoogleTest
  # shard (GTEST_TOTAL_SHARDS / GTEST_SHARD_INDEX), instead of one per test; a failure names its test in the output.
  set(HSCOT_UNIT_TEST_SHARDS 12)
  math(EXPR last_shard "${HSCOT_UNIT_TEST_SHARDS} - 1")
  foreach(shard RANGE ${last_shard})
    add_test(NAME unit.shard-${shard} COMMAND hscot_tests)
    set_tests_properties(unit.shard-${shard} PROPERTIES
      ENVIRONMENT "GTEST_TOTAL_SHARDS=${HSCOT_UNIT_TEST_SHARDS};GTEST_SHARD_INDEX=${shard}" TIMEOUT 1200)
  endforeach()
else()
  gtest_discover_tests(hscot_tests DISCOVERY_TIMEOUT 60)
endif()

# End-to-end tests of the CLI binary.
foreach(cli_case help env-list env-show export-import solve demo-determinism feedback run sweep-kill shard slurm bad-input
                 own-families own-families-errors tabular golden
                 analyze blind-spots queries queries-people noise respondents)
  add_test(NAME cli.${cli_case} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_test.sh $<TARGET_FILE:hscot_cli> ${cli_case})
endforeach()

# The answering page in a real headless Chromium (Debian's chromium, chromium-driver, python3-selenium): an exported
# HSCOT teaching set answered through the page's controls, its answers.json imported (skipped, exit 77, where
# Chromium cannot start). Not under the sanitizers (the browser is the slow part; the import runs in cli.queries).
if(NOT HSCOT_SANITIZE)
  add_test(NAME queries.browser
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/queries/browser_test.py $<TARGET_FILE:hscot_cli>
                   ${CMAKE_CURRENT_SOURCE_DIR}/data/queries/gridworld.toml ${CMAKE_CURRENT_BINARY_DIR}/queries-browser)
  set_tests_properties(queries.browser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600
                       ENVIRONMENT "HSCOT_PYTHON_DIR=${PROJECT_SOURCE_DIR}/python")
  # Rankings with demonstrations: the order widget answered with buttons, keys and drags.
  add_test(NAME queries.browser.ranking
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/queries/browser_test.py $<TARGET_FILE:hscot_cli>
                   ${CMAKE_CURRENT_SOURCE_DIR}/data/queries/gridworld-ranking.toml
                   ${CMAKE_CURRENT_BINARY_DIR}/queries-browser-ranking)
  set_tests_properties(queries.browser.ranking PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600
                       ENVIRONMENT "HSCOT_PYTHON_DIR=${PROJECT_SOURCE_DIR}/python")
  # The people profile in a 1366x768 viewport (browser_test.py --people 15): short paths, cells drawn as their kind,
  # the study's instructions and shuffle, playback keys, skip and "equally good". GridWorld and LavaGap from configs;
  # the Python-built lake is in tests/python (it needs the module).
  foreach(people_case gridworld lavagap)
    if(people_case STREQUAL gridworld)
      set(people_config ${PROJECT_SOURCE_DIR}/configs/queries/people.toml)
    else()
      set(people_config ${CMAKE_CURRENT_SOURCE_DIR}/data/queries/people-lavagap.toml)
    endif()
    add_test(NAME queries.browser.people-${people_case}
             COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/queries/browser_test.py $<TARGET_FILE:hscot_cli>
                     ${people_config} ${CMAKE_CURRENT_BINARY_DIR}/queries-browser-people-${people_case} --people 15)
    set_tests_properties(queries.browser.people-${people_case} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600
                         ENVIRONMENT "HSCOT_PYTHON_DIR=${PROJECT_SOURCE_DIR}/python")
  endforeach()
endif()

# The study server (hscot queries serve) on loopback: 200 simulated respondents over HTTP with a SIGKILL midway (every
# acknowledged answer stored once), refused requests, the bind and database checks; and two Chromium sessions answering
# through the served page (skipped, exit 77, where Chromium cannot start; not under the sanitizers).
add_test(NAME queries.server
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/queries/server_test.py $<TARGET_FILE:hscot_cli>
                 ${CMAKE_CURRENT_SOURCE_DIR}/data/queries/gridworld.toml ${CMAKE_CURRENT_BINARY_DIR}/queries-server)
set_tests_properties(queries.server PROPERTIES TIMEOUT 600)
if(NOT HSCOT_SANITIZE)
  add_test(NAME queries.server.browser
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/queries/server_test.py --browser
                   $<TARGET_FILE:hscot_cli> ${CMAKE_CURRENT_SOURCE_DIR}/data/queries/gridworld.toml
                   ${CMAKE_CURRENT_BINARY_DIR}/queries-server-browser)
  set_tests_properties(queries.server.browser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600
                       ENVIRONMENT "HSCOT_PYTHON_DIR=${PROJECT_SOURCE_DIR}/python")
endif()

# The bad-input table (tests/cli/hardening_test.sh): one test per class of hostile input.
# The sanitized build runs the classes without a virtual-memory limit (HSCOT_SANITIZED).
foreach(hardening_class overflow silent-acceptance output-after-error memory cost messages concurrency signals
                        escaping)
  add_test(NAME cli.hardening.${hardening_class}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/hardening_test.sh $<TARGET_FILE:hscot_cli> ${hardening_class})
  set_tests_properties(cli.hardening.${hardening_class} PROPERTIES ENVIRONMENT "HSCOT_SANITIZED=${HSCOT_SANITIZE}")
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

# Every results table and quoted figure of README.md and docs/ is a generated block that is fresh: not edited by hand,
# generated after the golden results and its configs last changed (scripts/refresh-docs.sh regenerates them).
add_test(NAME docs.freshness COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/freshness_test.py)

# The includes between the code's parts follow the architecture picture tests/architecture/architecture.json (every
# file in one part, every include between parts an arrow of it, no "never" rule broken) and dispatch on the feedback
# modality stays in the modality descriptors; the self-test shows the check failing on small trees.
add_test(NAME architecture.layering COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/architecture/layering_test.py)
add_test(NAME architecture.selftest
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/architecture/layering_selftest.py)

# The Python module's tests (when it is built).
if(HSCOT_BUILD_PYTHON)
  add_subdirectory(python)
endif()
