// duet — probing on binary columns at the root (internal).
//
// For a binary column y, each value v in {0, 1} is tried in turn: y is fixed
// to v and the row activity bounds are propagated (the same rule as
// presolve's bound tightening, see presolve.h, iterated over the rows of the
// columns that changed). What the two propagations give:
//  - y = v makes the rows infeasible: y = 1 - v in every feasible point (a
//    fixing);
//  - column x_j gets the upper bound u0 under y = 0 and u1 under y = 1 (its
//    global bound when propagation did not tighten it): every feasible point
//    satisfies the implied bound inequality
//        x_j <= u0 + (u1 - u0) y,
//    and symmetrically x_j >= l0 + (l1 - l0) y for lower bounds. Both hold
//    at y = 0 and y = 1 by construction, and y takes no other value.
// The implied bounds are kept when one side is tighter than the global bound
// by a margin; they are separated as cuts (implied bound cuts) and those
// with u0 = 0 = lower bound serve as variable upper bounds x_j <= u1 y in
// c-MIR's bound substitution (symmetrically for lower bounds).
//
// Work is bounded: propagation visits at most a budget of row entries over
// all probes, and continuous bounds count as changed only when they move by
// a relative 1e-3 of the column's range (so cycles of rows converge).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "duet/base/termination.h"
#include "duet/milp/lp_model.h"
#include "mip/cuts.h"

namespace duet::milp::mip {

/// Under y = 0 the column lies in its bound b0, under y = 1 in b1 (upper: x <=
/// b, lower: x >= b). Never both infinite.
struct ImpliedBound {
  int bin = -1;
  int col = -1;
  bool upper = true;
  double b0 = 0.0;
  double b1 = 0.0;
};

struct ProbingResult {
  bool infeasible = false;         ///< both values of some binary are infeasible
  std::vector<int> fixed_to_zero;  ///< binaries for which y = 1 is infeasible
  std::vector<int> fixed_to_one;   ///< binaries for which y = 0 is infeasible
  std::vector<ImpliedBound> implied;
  int probed = 0;         ///< binaries probed (both values)
  std::int64_t work = 0;  ///< row entries visited
};

struct ProbingOptions {
  double feasibility_tol = 1e-6;
  std::int64_t work_limit = 20000000;  ///< row entries visited over all probes at most
  int max_implied_per_probe = 2000;    ///< implied bounds kept per binary at most
};

/// Probes the binary columns of `model` (rows as given, bounds lb / ub).
ProbingResult probeBinaries(const LpModel& model, std::span<const double> lb, std::span<const double> ub,
                            std::span<const char> is_integer, const ProbingOptions& opt,
                            const duet::Termination& term);

/// Variable bounds for c-MIR from implied bounds: x <= b0 + (b1 - b0) y with
/// b0 <= 0 gives x <= b1 y (at y = 0, x <= b0 <= 0), x >= b0 + (b1 - b0) y
/// with b0 >= 0 gives x >= b1 y (b1 relaxed as in impliedBoundCut, |b0| <=
/// 1e-9 taken as 0).
/// Only continuous columns without a variable bound in vlb / vub get one.
void addImpliedVariableBounds(std::span<const ImpliedBound> implied, std::span<const char> is_integer,
                              std::vector<VariableBound>& vlb, std::vector<VariableBound>& vub);

/// The implied bound cut of ib in ">=" form (see the file comment), with its
/// constant relaxed by a tolerance of the bound values for round-off.
[[nodiscard]] Cut impliedBoundCut(const ImpliedBound& ib);

}  // namespace duet::milp::mip
