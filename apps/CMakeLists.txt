# The `duet` command. Each subcommand lives in its own cmd_*.cpp and registers
# itself through commands.h (one add*Command line in main.cpp). The commands are a thin
# layer over the library facade (duet_facade, duet/duet.h).
add_executable(duet
  main.cpp
  commands.cpp
  cmd_check.cpp
  cmd_generate.cpp
  cmd_milp.cpp
  cmd_lp.cpp
  cmd_solve.cpp
  cmd_compare.cpp
  cmd_tsp.cpp
  cmd_render.cpp
  cmd_smooth.cpp
  cmd_bench.cpp
  status_line.cpp
)
target_include_directories(duet PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(duet PRIVATE duet_facade nlohmann_json::nlohmann_json CLI11::CLI11 spdlog::spdlog fmt::fmt)
duet_target_warnings(duet)
# duet bench plot runs bench/plot_bench.py of the source tree (or --script / DUET_BENCH_PLOT).
target_compile_definitions(duet PRIVATE DUET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
