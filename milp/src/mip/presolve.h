// duet — light MIP presolve (internal).
//
// Works on a copy of the model; no column is removed, so postsolve of a
// primal point is the identity (fixed columns stay in the LP as fixed
// variables, which the simplex treats as constants).
//  1. integer bounds rounded inward: l <- ceil(l - tol), u <- floor(u + tol);
//  2. activity-based bound tightening (a few passes): for a row with finite
//     upper bound U and finite minimum activity L_min,
//     a_j > 0:  x_j <= l_j + (U - L_min) / a_j,  a_j < 0:  x_j >= u_j + (U - L_min) / a_j,
//     and symmetrically for the lower bound; rounded for integer columns,
//     used for continuous columns only when it tightens by a relative 1e-3;
//  3. coefficient tightening for binary columns in one-sided rows
//     sum a_k x_k <= U with maximum activity M finite (M taken at x_j = 0
//     for a_j < 0): a_j > 0 and M - a_j < U: the row cannot bind with
//     x_j = 0, so with d = U - (M - a_j), a_j <- a_j - d and U <- U - d;
//     a_j < 0 and M + a_j < U: the row cannot bind with x_j = 1, so with
//     d = U - (M + a_j), a_j <- a_j + d (x <= U y with x <= u < U becomes
//     x <= u y). The same mixed-integer points, a tighter LP;
//  4. rows whose activity range lies inside their bounds are removed.
// Each pass is O(nnz). Infeasibility (l > u after tightening, or a row whose
// activity range misses its bounds) is reported, never thrown.
#pragma once

#include <vector>

#include "duet/milp/lp_model.h"

namespace duet::milp::mip {

struct PresolveStats {
  bool infeasible = false;
  int removed_rows = 0;
  int tightened_bounds = 0;
  int tightened_coefficients = 0;
  int applied_continuous_bounds = 0;  ///< implied continuous bounds written to the model
};

/// Presolves `model` in place (minimisation or maximisation alike: the
/// objective is untouched). When given, implied_lower / implied_upper receive
/// the bounds that presolve derived for every column (for continuous columns
/// they may be tighter than the model's, which keeps only those it needs):
/// valid for every feasible point, e.g. for bound substitution in cuts.
PresolveStats presolveMip(LpModel& model, double feasibility_tol,
                          std::vector<double>* implied_lower = nullptr,
                          std::vector<double>* implied_upper = nullptr);

}  // namespace duet::milp::mip
