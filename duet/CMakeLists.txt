# duet_facade (alias duet::duet): the library behind the `duet` command — solve /
# compare / check / generate / render, the registry of methods and planners, and the
# oracle factory. Its public headers use core and check types, so those are PUBLIC;
# the planners, geometry and fmt are used inside its .cpp files only.
add_library(duet_facade
  src/registry.cpp
  src/solve.cpp
  src/io.cpp
  src/render.cpp
)
add_library(duet::duet ALIAS duet_facade)
target_include_directories(duet_facade PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(duet_facade PUBLIC duet_base duet_core duet_check PRIVATE duet_planners duet_geometry fmt::fmt
  nlohmann_json::nlohmann_json)
duet_target_warnings(duet_facade)
