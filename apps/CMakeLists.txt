# The `duet` command. Each subcommand lives in its own cmd_*.cpp and registers
# itself through commands.h.
add_executable(duet
  main.cpp
)
target_include_directories(duet PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(duet PRIVATE duet_core duet_planners duet_milp CLI11::CLI11 spdlog::spdlog fmt::fmt)
duet_target_warnings(duet)
