# duet_check: the independent plan checker behind `duet check` (picker plans exactly,
# Kuka plans at its resolution). Uses duet_scene (the problem as geometry: Kuka scene,
# obstacle polygons) and below; never duet_planners, so that it shares no code with what
# it checks beyond the problem model and the scene (DESIGN §2). Used by apps/ and tests.
add_library(duet_check
  src/plan_checker.cpp
  src/kuka_plan_checker.cpp
  src/async_plan_checker.cpp
)
target_include_directories(duet_check PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}> PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
duet_library(duet_check check)
target_link_libraries(duet_check PUBLIC duet_core PRIVATE duet_scene fmt::fmt)
duet_target_warnings(duet_check)
