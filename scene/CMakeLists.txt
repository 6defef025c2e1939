# duet_scene: what turns a problem (core) into geometry: the Kuka scene (arms, collision
# world, grasp frame, held box, grasp reachability), picker reachability, the obstacle
# polygons, and the geometric problem validation behind scene::readProblemFile.
# Uses duet_core and duet_geometry only; used by duet_check and duet_planners, which
# share nothing else (DESIGN §2).
add_library(duet_scene
  src/version.cpp
  src/obstacles.cpp
  src/kuka_scene.cpp
  src/picker_reachability.cpp
  src/problem_validation.cpp
)
target_include_directories(duet_scene PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}> PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
duet_library(duet_scene scene)
target_link_libraries(duet_scene PUBLIC duet_core duet_geometry)
duet_target_warnings(duet_scene)
