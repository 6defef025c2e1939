# duet_geometry: planar geometry (CGAL inside .cpp files only), closest approach
# of moving discs, later Bullet arm collision. Uses no other duet target.
add_library(duet_geometry
  src/version.cpp
)
target_include_directories(duet_geometry PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(duet_geometry PUBLIC Eigen3::Eigen)
duet_target_warnings(duet_geometry)
