# duet_planners: motion domains implementing core's MotionOracle (picker,
# Kuka), PRM roadmaps, dRRT*, two-disc coordination. Uses duet_core and duet_geometry.
add_library(duet_planners
  src/version.cpp
  src/two_disc_coordination.cpp
  src/disc_pair_motion.cpp
  src/picker_oracle.cpp
  src/picker_reachability.cpp
  src/box_space.cpp
  src/roadmap.cpp
  src/drrt.cpp
  src/drrt_search.cpp
  src/picker_space.cpp
  src/kuka_space.cpp
  src/kuka_oracle.cpp
)
target_include_directories(duet_planners PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# duet_check: the Kuka scene (check/kuka_scene.h) is the checker's, so that planner and
# checker build the same collision world from a problem.
target_link_libraries(duet_planners PUBLIC duet_core duet_geometry PRIVATE duet_check)
duet_target_warnings(duet_planners)
