# duet_core: problem and plan model, cost, file formats, instance generators, and
# later the task-level algorithms (TOM, exact MILP, exhaustive search, baselines,
# lazy evaluation). Uses duet_milp only; knows no geometry (DESIGN §2).
add_library(duet_core
  src/version.cpp
  src/matching.cpp
  src/model.cpp
  src/plan.cpp
  src/solution.cpp
  src/duration.cpp
  src/io.cpp
  src/random.cpp
  src/picker_generator.cpp
  src/kuka_generator.cpp
  src/motion_oracle.cpp
  src/motion_costs.cpp
  src/tour_solver.cpp
  src/transfer_graph.cpp
  src/rearrangement.cpp
  src/rearrangement_milp.cpp
  src/rearrangement_bound.cpp
  src/exhaustive_tree.cpp
)
# The generator's output must not depend on the compiler contracting a*b+c into FMA.
set_source_files_properties(src/picker_generator.cpp src/kuka_generator.cpp src/random.cpp src/model.cpp
  PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
target_include_directories(duet_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}> PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# The public headers include only duet_milp's (and the standard library).
target_link_libraries(duet_core PUBLIC duet_milp PRIVATE Eigen3::Eigen nlohmann_json::nlohmann_json)
duet_library(duet_core core)
duet_target_warnings(duet_core)
# LEMON's maps do not compile as C++20: the one file that uses LEMON is C++17
# (its header duet/core/matching.h is C++17-clean).
set_source_files_properties(src/matching.cpp PROPERTIES COMPILE_OPTIONS "-std=c++17")
# GCC 12 with -fsanitize=address,undefined reports -Wmaybe-uninitialized inside LEMON's
# maps (lemon/bits/array_map.h) as inlined into this file: warnings of the middle end
# are not suppressed for system headers there. Off for this one file only.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_property(SOURCE src/matching.cpp APPEND PROPERTY COMPILE_OPTIONS "-Wno-maybe-uninitialized")
endif()
target_link_libraries(duet_core PRIVATE LEMON::lemon)
# MotionOracle::prefetch runs queries on std::jthread workers.
find_package(Threads REQUIRED)
target_link_libraries(duet_core PUBLIC Threads::Threads)
