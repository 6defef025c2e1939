# duet_core: problem and plan model, cost, file formats, task-level algorithms
# (TOM, exact MILP, exhaustive search, baselines, lazy evaluation). Uses duet_milp.
add_library(duet_core
  src/version.cpp
  src/matching.cpp
)
target_include_directories(duet_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(duet_core PUBLIC duet_milp Eigen3::Eigen nlohmann_json::nlohmann_json)
target_compile_definitions(duet_core PUBLIC DUET_VERSION="${PROJECT_VERSION}")
duet_target_warnings(duet_core)
# LEMON's maps do not compile as C++20: the one file that uses LEMON is C++17
# (its header duet/core/matching.h is C++17-clean).
set_source_files_properties(src/matching.cpp PROPERTIES COMPILE_OPTIONS "-std=c++17")
target_link_libraries(duet_core PRIVATE LEMON::lemon)
