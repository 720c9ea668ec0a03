# The fuzz targets (docs/development.md, "Fuzzing"): one file per target, each defining LLVMFuzzerTestOneInput.
# With HSCOT_BUILD_FUZZERS (clang, the asan preset) each links libFuzzer, and ctest fuzzes it for HSCOT_FUZZ_SECONDS
# (fuzz.<Target>). Without it (gcc) each links ReplayMain.cpp instead. In both, fuzz.<Target>.replay runs every input
# of corpus/<Target>/ and regressions/<Target>/ once.
set(HSCOT_FUZZ_TARGETS MdpJsonFuzzer FamilyPackFuzzer LayoutTextFuzzer TomlConfigFuzzer AnswersFuzzer
                       StudyRequestFuzzer)
set(HSCOT_FUZZ_SECONDS 30 CACHE STRING "Seconds each fuzz.<Target> test fuzzes (HSCOT_BUILD_FUZZERS)")

if(NOT HSCOT_BUILD_FUZZERS)
  add_library(hscot_fuzz_replay_main OBJECT ReplayMain.cpp)
  target_link_libraries(hscot_fuzz_replay_main PRIVATE hscot::hscot)
  hscot_set_warnings(hscot_fuzz_replay_main)
endif()

foreach(target ${HSCOT_FUZZ_TARGETS})
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE hscot::hscot)
  if(target STREQUAL StudyRequestFuzzer)  # the study server's request parser (study/StudyRequests.hpp)
    target_link_libraries(${target} PRIVATE hscot::study)
  endif()
  hscot_set_warnings(${target})
  if(HSCOT_BUILD_FUZZERS)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  else()
    target_link_libraries(${target} PRIVATE hscot_fuzz_replay_main)
  endif()
  if(HSCOT_BUILD_TESTS)
    add_test(NAME fuzz.${target}.replay
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_test.sh replay $<TARGET_FILE:${target}>
                     ${CMAKE_CURRENT_SOURCE_DIR} ${target})
    set_tests_properties(fuzz.${target}.replay PROPERTIES TIMEOUT 300)
    if(HSCOT_BUILD_FUZZERS)
      # New inputs go to the build tree's corpus (the first folder), never to the repository's.
      add_test(NAME fuzz.${target}
               COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_test.sh fuzz $<TARGET_FILE:${target}>
                       ${CMAKE_CURRENT_SOURCE_DIR} ${target} ${CMAKE_CURRENT_BINARY_DIR} ${HSCOT_FUZZ_SECONDS})
      math(EXPR fuzz_timeout "${HSCOT_FUZZ_SECONDS} + 120")
      set_tests_properties(fuzz.${target} PROPERTIES TIMEOUT ${fuzz_timeout})
    endif()
  endif()
endforeach()
