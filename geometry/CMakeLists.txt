# duet_geometry: planar geometry (CGAL inside .cpp files only), closest approach
# of moving discs, Kuka arm kinematics (NLopt IK) and Bullet arm collision. Uses only
# duet_base. CGAL appears in src/cgal_ops.cpp only (one heavy translation
# unit), Bullet in src/arm_collision.cpp only, NLopt in src/kuka_ik.cpp only.
add_library(duet_geometry
  src/version.cpp
  src/cgal_ops.cpp
  src/polygon.cpp
  src/clearance.cpp
  src/free_space.cpp
  src/reach_region.cpp
  src/closest_approach.cpp
  src/kuka_arm.cpp
)
target_include_directories(duet_geometry PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}> PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# Bullet's and NLopt's compile flags (BT_USE_DOUBLE_PRECISION, NLOPT_DLL) stay on the
# one file that includes each: object libraries whose objects are folded into
# duet_geometry (as sources, so that no object library appears in the installed
# export), and the other files (the CGAL one above all) keep their flags and ccache entries.
add_library(duet_geometry_bullet OBJECT src/arm_collision.cpp)
target_link_libraries(duet_geometry_bullet PRIVATE duet_base Eigen3::Eigen PkgConfig::BULLET)
add_library(duet_geometry_nlopt OBJECT src/kuka_ik.cpp)
target_link_libraries(duet_geometry_nlopt PRIVATE duet_base Eigen3::Eigen NLopt::nlopt)
foreach(part duet_geometry_bullet duet_geometry_nlopt)
  target_include_directories(${part} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR}/src)
  duet_target_warnings(${part})
endforeach()
target_sources(duet_geometry PRIVATE $<TARGET_OBJECTS:duet_geometry_bullet> $<TARGET_OBJECTS:duet_geometry_nlopt>)
target_link_libraries(duet_geometry PUBLIC duet_base Eigen3::Eigen PRIVATE CGAL::CGAL PkgConfig::BULLET NLopt::nlopt)
duet_library(duet_geometry geometry)
duet_target_warnings(duet_geometry)
# GCC 12 reports -Wmaybe-uninitialized inside CGAL's inlined templates (the empty
# traits object of Polygon_2::is_simple): not our code, silence it for this file.
# (GCC's option: clang has no -Wmaybe-uninitialized.)
set(DUET_CGAL_TU_OPTIONS "")
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set(DUET_CGAL_TU_OPTIONS -Wno-maybe-uninitialized)
endif()
# UBSan's vptr check reports CGAL's arrangement iterators' downcasts (Arr_face to Face),
# a known false positive (CGAL issues #5241, #9140): off for this file only.
if(DUET_SANITIZE OR DUET_FUZZ)
  list(APPEND DUET_CGAL_TU_OPTIONS -fno-sanitize=vptr)
endif()
set_source_files_properties(src/cgal_ops.cpp PROPERTIES COMPILE_OPTIONS "${DUET_CGAL_TU_OPTIONS}")
