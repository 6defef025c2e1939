# duet_facade (duet::duet): the library behind the `duet` command — solve / compare /
# check / generate / render, the registry of methods and planners, and the oracle
# factory (duet/duet.h, docs/library.md). Its public headers use base, core and check
# types, so those are PUBLIC; the planners, the scene, geometry, fmt and JSON are used
# inside its .cpp files only.
add_library(duet_facade
  src/registry.cpp
  src/solve.cpp
  src/io.cpp
  src/render.cpp
  src/kuka_render.cpp
  src/smooth.cpp
  src/bench.cpp
)
target_include_directories(duet_facade PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
duet_library(duet_facade duet)
target_link_libraries(duet_facade PUBLIC duet_base duet_core duet_check
  PRIVATE duet_planners duet_scene duet_geometry fmt::fmt nlohmann_json::nlohmann_json)
duet_target_warnings(duet_facade)
