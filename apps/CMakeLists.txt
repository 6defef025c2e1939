# The `duet` command. Each subcommand lives in its own cmd_*.cpp and registers
# itself through commands.h (one add*Command line in main.cpp).
add_executable(duet
  main.cpp
  commands.cpp
  cmd_check.cpp
  cmd_generate.cpp
  cmd_milp.cpp
  cmd_lp.cpp
  cmd_solve.cpp
  cmd_compare.cpp
  method_run.cpp
  collision_checked_oracle.cpp
  cmd_tsp.cpp
  cmd_render.cpp
  plan_render.cpp
)
target_include_directories(duet PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(duet PRIVATE duet_check duet_core duet_planners duet_scene duet_milp nlohmann_json::nlohmann_json
  CLI11::CLI11 spdlog::spdlog fmt::fmt)
duet_target_warnings(duet)
