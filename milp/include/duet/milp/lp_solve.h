// duet — one-call LP solve: optional presolve, the dual simplex, postsolve.
//
//   solveLp(P):  P --presolve--> P' --DualSimplex--> (x', y', B') --postsolve-->
//                (x, y, B) --DualSimplex on P warm-started at B--> result
//
// The last step ("cleanup") normally takes no or few iterations: it checks
// the postsolved basis on the original model with the simplex's own
// tolerances, so the result has the same guarantees as solving P directly.
// When presolve finds the model infeasible or unbounded, or the reduced solve
// does not end optimal, P itself is solved from the slack basis so that the
// answer carries its certificate for P (a Farkas vector or a primal ray).
// Time limits cover all the steps together. The Termination of
// options.simplex (deadline + cancel flag) is checked between the steps and
// inside every simplex solve (every few iterations); when it fires, the result
// has status time_limit (deadline) or interrupted (cancel flag) and, if the stop
// came before the cleanup solve, no solution.
#pragma once

#include "duet/milp/dual_simplex.h"
#include "duet/milp/lp_model.h"
#include "duet/milp/presolve.h"

namespace duet::milp {

struct LpSolveOptions {
  bool presolve = true;                  ///< run presolve before the simplex
  PresolveOptions presolve_options{};
  DualSimplex::Options simplex{};        ///< includes the time limit, iteration limit and log hook
};

struct LpSolveResult {
  LpResult lp;                             ///< status, objective, solution for the ORIGINAL model
  bool presolved = false;                  ///< whether the answer came through presolve
  PresolveStatus presolve_status = PresolveStatus::kReduced;
  PresolveStats presolve{};                ///< what presolve removed (zero when off)
  std::int64_t reduced_iterations = 0;     ///< iterations on the reduced model
  std::int64_t cleanup_iterations = 0;     ///< iterations of the final solve on the original model
};

/// Solves `model` (throws ModelError if it is invalid). lp.iterations and
/// lp.time_s cover all steps.
[[nodiscard]] LpSolveResult solveLp(const LpModel& model, const LpSolveOptions& options = {});

}  // namespace duet::milp
