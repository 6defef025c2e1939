# duet_milp: LP dual simplex on a SuiteSparse LU, branch-and-cut, MPS I/O, TSP models.
# Uses duet_base only.
add_library(duet_milp
  src/lp_model.cpp
  src/mps_reader.cpp
  src/mps_writer.cpp
  src/mip/cuts.cpp
  src/mip/heuristics.cpp
  src/mip/presolve.cpp
  src/mip/mip_solver.cpp
  src/mip/branching.cpp
  src/mip/cut_pool.cpp
  src/mip/lp_relaxation.cpp
  src/mip/node_queue.cpp
  src/mip/primal_heuristics.cpp
  src/mip/probing.cpp
  src/basis_factor.cpp
  src/dual_simplex.cpp
  src/presolve.cpp
  src/lp_solve.cpp
)
target_include_directories(duet_milp PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}> PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(duet_milp PUBLIC duet_base PRIVATE fmt::fmt SuiteSparse::klu SuiteSparse::umfpack)
duet_library(duet_milp milp)
duet_target_warnings(duet_milp)

# TSP building blocks (duet/milp/tsp): TSPLIB I/O, exact references, assignment
# bound and heuristic, subtour separation.
target_sources(duet_milp PRIVATE
  src/tsp/cost_matrix.cpp
  src/tsp/tsplib.cpp
  src/tsp/exact_reference.cpp
  src/tsp/separation.cpp
  src/tsp/comb_separation.cpp
  src/tsp/heuristic.cpp
  src/tsp/atsp_solver.cpp
)
