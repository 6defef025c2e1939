// duet — light MIP presolve (internal).
//
// Works on a copy of the model; no column is removed, so postsolve of a
// primal point is the identity (fixed columns stay in the LP as fixed
// variables, which the simplex treats as constants).
//  1. integer bounds rounded inward: l <- ceil(l - tol), u <- floor(u + tol);
//  2. activity-based bound tightening on integer columns (a few passes): for a
//     row with finite upper bound U and finite minimum activity L_min,
//     a_j > 0:  x_j <= l_j + (U - L_min) / a_j,  a_j < 0:  x_j >= u_j + (U - L_min) / a_j,
//     and symmetrically for the lower bound, rounded for integer columns;
//  3. coefficient tightening for binary columns in one-sided rows
//     sum a_k x_k <= U with maximum activity M finite and a_j > 0: when
//     M - a_j < U the row cannot bind with x_j = 0, so with d = U - (M - a_j)
//     a_j <- a_j - d and U <- U - d (the same integer points, a tighter LP);
//  4. rows whose activity range lies inside their bounds are removed.
// Each pass is O(nnz). Infeasibility (l > u after tightening, or a row whose
// activity range misses its bounds) is reported, never thrown.
#pragma once

#include "duet/milp/lp_model.h"

namespace duet::milp::mip {

struct PresolveStats {
  bool infeasible = false;
  int removed_rows = 0;
  int tightened_bounds = 0;
  int tightened_coefficients = 0;
};

/// Presolves `model` in place (minimisation or maximisation alike: the
/// objective is untouched).
PresolveStats presolveMip(LpModel& model, double feasibility_tol);

}  // namespace duet::milp::mip
