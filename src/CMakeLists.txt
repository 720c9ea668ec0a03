# The hscot library: every stage of the pipeline (one folder per stage). The CLI and the tests link hscot::hscot.
file(GLOB HSCOT_LIBRARY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp)
add_library(hscot STATIC ${HSCOT_LIBRARY_SOURCES})
add_library(hscot::hscot ALIAS hscot)
set_target_properties(hscot PROPERTIES POSITION_INDEPENDENT_CODE ON)  # also linked into the Python module
target_include_directories(hscot PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_compile_definitions(hscot PUBLIC HSCOT_VERSION="${PROJECT_VERSION}")
target_compile_definitions(hscot PRIVATE HSCOT_PYTHON_DIR="${PROJECT_SOURCE_DIR}/python")
target_link_libraries(hscot PUBLIC Eigen3::Eigen fmt::fmt nlohmann_json::nlohmann_json Threads::Threads
                            PRIVATE PkgConfig::CLP tomlplusplus::tomlplusplus)
hscot_set_warnings(hscot)
