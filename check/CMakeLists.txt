# duet_check: checks that need both the model (core) and geometry: the geometric part of
# problem validation (objects vs obstacles, Kuka homes), the plan checker behind
# `duet check`, and the Kuka scene (arms, collision world, grasp reachability).
# Uses duet_core and duet_geometry; used by apps/, bench/ and tests.
add_library(duet_check
  src/problem_validation.cpp
  src/plan_checker.cpp
  src/kuka_scene.cpp
  src/kuka_plan_checker.cpp
)
target_include_directories(duet_check PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(duet_check PUBLIC duet_core duet_geometry PRIVATE fmt::fmt)
duet_target_warnings(duet_check)
