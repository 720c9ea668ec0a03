# The hscot library: every stage of the pipeline. The CLI and the tests link hscot::hscot.
add_library(hscot STATIC
  core/AtomicFile.cpp
  core/Parallel.cpp
  core/Rng.cpp
  env/FourMoveGrid.cpp
  env/GridLayout.cpp
  env/GridWorld.cpp
  env/LavaFeatures.cpp
  env/LavaWorld.cpp
  env/LayoutText.cpp
  env/MdpJson.cpp
  env/MinigridLava.cpp
  env/PolicyText.cpp
  env/Registry.cpp
  env/SolvedFamily.cpp
  env/TwoMdpExample.cpp
  experiment/SolverDemo.cpp
  mdp/DiscountedSums.cpp
  mdp/Mdp.cpp
  mdp/Policy.cpp
  mdp/PolicyEvaluation.cpp
  mdp/SuccessorFeatures.cpp
  mdp/ValueIteration.cpp
)
add_library(hscot::hscot ALIAS hscot)
target_include_directories(hscot PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_compile_definitions(hscot PUBLIC HSCOT_VERSION="${PROJECT_VERSION}")
target_link_libraries(hscot PUBLIC Eigen3::Eigen fmt::fmt nlohmann_json::nlohmann_json Threads::Threads)
hscot_set_warnings(hscot)
