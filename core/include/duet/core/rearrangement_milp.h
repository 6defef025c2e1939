// duet — the exact rearrangement MILP (paper Section IV-B, Eqs. A-I) as a method, on
// duet's own branch-and-cut (milp/mip_solver.h).
//
// Graph. Vertices: the home vertex S and every possible transfer w of the plan space
// whose cost(T(w)) is finite (transfer_graph.h possibleTransfers: ordered pairs of
// distinct objects the arms reach; in the general space also (o, idle) and (idle, o);
// in the paired space with odd n the half-idle transfers). Arcs e = (u, v): u != v
// transfers sharing no object, plus S -> v and v -> S, each with a finite transit;
//     cost_e = cost(T(w_u)) + cost(M(w_u -> w_v)),   cost(T(S)) = 0.
// A tour S -> w_1 -> ... -> w_m -> S then costs exactly Eq. 4 of the plan w_1..w_m.
//
// Model (binary x_e):
//   [C]-[E]  x(delta-(v)) = x(delta+(v)) <= 1      for every transfer vertex v
//   [F]-[G]  x(delta+(S)) = x(delta-(S)) = 1       (n >= 1)
//   [H]      sum_{v contains o} x(delta-(v)) = 1   for every object o
//   paired, n odd:  sum_{v half-idle} x(delta-(v)) = 1   (exactly one idle transfer)
//   [I]      no cycle avoiding S, added lazily (SubtourHandler below).
// Vertices are optional (only the visited ones carry flow), so the classical
// x(delta+(T)) >= 1 is invalid. For a vertex set T not containing S and any k in T,
//     x(delta+(T)) >= x(delta-(k))                                        (*)
// is valid: if k is visited, the single tour through S enters k and must later leave
// T to return to S, so some arc leaves T; if k is not visited the right side is 0.
// An integer candidate with a cycle C avoiding S has x(delta+(C)) = 0 and
// x(delta-(k)) = 1 for k in C, so (*) for T = C is violated by 1: check() returns (*)
// for every k of every such cycle. separate() applies the same rows to the components
// of the support {x_e > 0.5} of a fractional point that do not reach S, when violated.
//
// The exported model (buildRearrangementMilp with kCompactMtz) replaces [I] by
// Miller-Tucker-Zemlin order variables 1 <= u_v <= n (continuous) and, for arcs
// between transfers, u_a - u_b + n x_ab <= n - 1; valid for optional vertices since
// a tour visits at most n transfers, numbered 1..m along the tour.
//
// Queries: every possible transfer once, every transit between object-disjoint
// transfers and from / to S once: with even n in the paired space exactly Eq. 6,
// nP2 + nP2 (n-2)P2 + 2 nP2. Model size O(T^2) arcs for T transfers (T = nP2 or
// nP2 + 2n): n = 10 gives ~8k arcs, n = 12 ~17k.
#pragma once

#include <string>
#include <vector>

#include "duet/core/rearrangement.h"
#include "duet/milp/lp_model.h"
#include "duet/milp/mip_solver.h"

namespace duet::core {

enum class SubtourFormulation {
  kLazy,        ///< [I] by a constraint handler (what the method solves)
  kCompactMtz,  ///< Miller-Tucker-Zemlin rows in the model (export for peers)
};

/// The model of the header comment with its graph (vertex 0 = S).
struct RearrangementMilp {
  milp::LpModel model;
  std::vector<Transfer> vertices;         ///< vertices[0] = kHome, then transfers
  std::vector<std::pair<int, int>> arcs;  ///< arc of column j (for j < arcs.size())
  std::string infeasible;                 ///< non-empty: no plan on the given costs (no model built)
};

/// Builds the model under `costs` (queries every cost it needs, see the header).
RearrangementMilp buildRearrangementMilp(MotionCosts& costs, PlanSpace space, SubtourFormulation subtours);

/// The branch-and-cut options MilpMethod uses by default: the engine's defaults with
/// pure best-bound node selection (plunge_gap_fraction = 0). Why: the LP relaxation of
/// this model is massively dual degenerate (many arcs of equal reduced cost), so the
/// bound of a down-branch x_e = 0 rarely moves; a plunge then always stays within the
/// plunging threshold and dives thousands of nodes deep without an integer point or a
/// better bound (n = 12, seed 3: 1400 nodes at the root bound in 120 s; best bound:
/// proven in 120 nodes).
milp::MipSolver::Options defaultMilpSolverOptions();

class MilpMethod : public RearrangementMethod {
 public:
  struct Options {
    milp::MipSolver::Options solver = defaultMilpSolverOptions();  ///< time_limit_s is capped and termination
                                                                   ///< set by the method's Termination
    bool separate_fractional = true;  ///< SubtourHandler::separate on fractional points
    /// Run TOM (eager, same costs: no query the model did not make) first and give its
    /// plan to the branch-and-cut as the start solution. Without an incumbent the engine
    /// searches depth-first, which on this model dives without end (n = 12, seed 5).
    bool start_from_tom = true;
    int max_objects = 14;  ///< refuse larger n (O(n^4) arcs and transit queries): ModelError
  };
  MilpMethod() : MilpMethod(Options{}) {}
  explicit MilpMethod(Options options) : options_(std::move(options)) {}
  std::string name() const override { return "milp"; }
  Candidate propose(MotionCosts& costs, PlanSpace space, const duet::Termination& term) override;

 private:
  Options options_;
};

}  // namespace duet::core
