# Python tests (pytest, Debian's python3-pytest) of the module hscot, one ctest test per file. They import the build
# tree's copy of the package and cross-check against the CLI binary of the same build.
file(GLOB HSCOT_PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(test_file ${HSCOT_PYTHON_TESTS})
  get_filename_component(test_name ${test_file} NAME_WE)
  add_test(NAME python.${test_name}
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file})
  set_tests_properties(python.${test_name} PROPERTIES
    ENVIRONMENT "PYTHONPATH=${HSCOT_PYTHON_BUILD_DIR};HSCOT_CLI=$<TARGET_FILE:hscot_cli>;PYTHONDONTWRITEBYTECODE=1"
    TIMEOUT 600)
endforeach()

# The one-command install into a virtual environment, then an import from outside the source tree.
add_test(NAME python.install
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}
                 ${Python_EXECUTABLE})

# The notebook-style example of docs/examples runs end to end (it draws with matplotlib).
add_test(NAME python.example
         COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/docs/examples/teaching_tour.py
                 --out ${CMAKE_CURRENT_BINARY_DIR}/example)
set_tests_properties(python.example PROPERTIES
  ENVIRONMENT "PYTHONPATH=${HSCOT_PYTHON_BUILD_DIR};PYTHONDONTWRITEBYTECODE=1"
  PASS_REGULAR_EXPRESSION "wrote .*teaching_tour.png")

# The answering page on a family built in Python from P dicts (tests/queries/make_lake.py), exported by the CLI from
# its result file and answered in headless Chromium with the people profile's checks (skipped, 77, without Chromium).
if(NOT HSCOT_SANITIZE)
  add_test(NAME queries.browser.people-lake
           COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/queries/browser_test.py $<TARGET_FILE:hscot_cli> lake
                   ${CMAKE_CURRENT_BINARY_DIR}/queries-browser-people-lake --people 15)
  set_tests_properties(queries.browser.people-lake PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600
    ENVIRONMENT "PYTHONPATH=${HSCOT_PYTHON_BUILD_DIR};HSCOT_PYTHON_DIR=${PROJECT_SOURCE_DIR}/python;PYTHONDONTWRITEBYTECODE=1")
endif()
