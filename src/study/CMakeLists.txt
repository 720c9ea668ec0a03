# The study server (include/hscot/study/, docs/queries.md "The study server"): answers stored in SQLite, served over
# HTTP with cpp-httplib. A library of its own over hscot, linked by the CLI and the tests only (not the Python module).
file(GLOB HSCOT_STUDY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(hscot_study STATIC ${HSCOT_STUDY_SOURCES})
add_library(hscot::study ALIAS hscot_study)
target_link_libraries(hscot_study PUBLIC hscot::hscot PRIVATE PkgConfig::HTTPLIB PkgConfig::SQLITE3)
hscot_set_warnings(hscot_study)
hscot_precompile_headers(hscot_study)
