# The hscot library: every stage of the pipeline (one folder per stage). The CLI and the tests link hscot::hscot.
file(GLOB HSCOT_LIBRARY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp)
# The study server is its own library (study/CMakeLists.txt): only the CLI and the tests link HTTP and SQLite.
list(FILTER HSCOT_LIBRARY_SOURCES EXCLUDE REGEX "/study/[^/]*$")
# The reference numbers (the paper's, the authors'), embedded from their one source, the data file.
set(HSCOT_REFERENCE_NUMBERS_FILE ${PROJECT_SOURCE_DIR}/data/reference/reference-numbers.json)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${HSCOT_REFERENCE_NUMBERS_FILE})
file(READ ${HSCOT_REFERENCE_NUMBERS_FILE} HSCOT_REFERENCE_NUMBERS_JSON)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/core/ReferenceNumbersData.cpp.in
               ${CMAKE_CURRENT_BINARY_DIR}/generated/ReferenceNumbersData.cpp @ONLY)
# The answering page of exported queries (queries/QueryPage.hpp), embedded from its template.
set(HSCOT_QUERY_PAGE_FILE ${CMAKE_CURRENT_SOURCE_DIR}/queries/page/index.html)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${HSCOT_QUERY_PAGE_FILE})
file(READ ${HSCOT_QUERY_PAGE_FILE} HSCOT_QUERY_PAGE_HTML)
# A string literal is bounded (Clang: 65,536 characters), so the page is embedded as raw-string pieces of at most
# 30,000 bytes, joined when the page is written.
string(LENGTH "${HSCOT_QUERY_PAGE_HTML}" HSCOT_QUERY_PAGE_LENGTH)
set(HSCOT_QUERY_PAGE_PIECES "")
set(HSCOT_QUERY_PAGE_OFFSET 0)
while(HSCOT_QUERY_PAGE_OFFSET LESS HSCOT_QUERY_PAGE_LENGTH)
  string(SUBSTRING "${HSCOT_QUERY_PAGE_HTML}" ${HSCOT_QUERY_PAGE_OFFSET} 30000 HSCOT_QUERY_PAGE_PIECE)
  string(APPEND HSCOT_QUERY_PAGE_PIECES "    R\"HSCOTPAGE(${HSCOT_QUERY_PAGE_PIECE})HSCOTPAGE\",\n")
  math(EXPR HSCOT_QUERY_PAGE_OFFSET "${HSCOT_QUERY_PAGE_OFFSET} + 30000")
endwhile()
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/queries/QueryPage.cpp.in
               ${CMAKE_CURRENT_BINARY_DIR}/generated/QueryPage.cpp @ONLY)
add_library(hscot STATIC ${HSCOT_LIBRARY_SOURCES} ${CMAKE_CURRENT_BINARY_DIR}/generated/ReferenceNumbersData.cpp
                         ${CMAKE_CURRENT_BINARY_DIR}/generated/QueryPage.cpp)
add_library(hscot::hscot ALIAS hscot)
# The two modality tables take each modality's descriptor by its payload type (modalityDescriptorOf<P>,
# questionDescriptorOf<P>), defined in the modality's own files: a table compiled in a batch after them would see
# the definitions after its use, so the tables are compiled on their own.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/feedback/ModalityTable.cpp
                            ${CMAKE_CURRENT_SOURCE_DIR}/queries/QuestionTable.cpp
                            PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
set_target_properties(hscot PROPERTIES POSITION_INDEPENDENT_CODE ON)  # also linked into the Python module
target_include_directories(hscot PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_compile_definitions(hscot PUBLIC HSCOT_VERSION="${PROJECT_VERSION}")
target_compile_definitions(hscot PRIVATE HSCOT_PYTHON_DIR="${PROJECT_SOURCE_DIR}/python")
target_link_libraries(hscot PUBLIC Eigen3::Eigen fmt::fmt nlohmann_json::nlohmann_json Threads::Threads
                            PRIVATE PkgConfig::CLP tomlplusplus::tomlplusplus)
hscot_set_warnings(hscot)
hscot_precompile_headers(hscot)
# The LP backend makeDefaultLpSolver() uses unless $HSCOT_LP_BACKEND names another (lp/LpBackends.hpp).
set(HSCOT_LP_BACKEND "clp" CACHE STRING "Default LP backend (lp/LpBackends.hpp): clp")
set_property(CACHE HSCOT_LP_BACKEND PROPERTY STRINGS clp)
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/lp/LpBackends.cpp PROPERTIES
  COMPILE_DEFINITIONS HSCOT_DEFAULT_LP_BACKEND="${HSCOT_LP_BACKEND}")

add_subdirectory(study)
