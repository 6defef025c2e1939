# duet_base: what every layer shares and nothing else: the termination condition
# (deadline + cancel flag, SIGINT flag) and the exception base duet::Error.
# Uses no other duet target; milp, geometry and everything above link it.
add_library(duet_base src/termination.cpp)
target_include_directories(duet_base PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
duet_target_warnings(duet_base)
