// duet — the incumbent of the branch-and-cut search and the cutoff it implies
// (internal).
//
// With incumbent value z* (internal, minimisation) and gap tolerance
//     tol(z*) = max(absolute_gap, relative_gap * |z*|),
// a node whose bound reaches cutoff = z* - tol(z*) holds nothing worth
// finding. When every objective coefficient is an integer on an integer
// column (and the offset is integral), every solution value is an integer,
// so the cutoff is z* - (1 - slack), slack = min(kIntegralObjectiveMaxSlack,
// kIntegralObjectiveRelSlack * max(1, |z*|)) for round-off (when this is
// larger than tol). Options::objective_cutoff caps the cutoff in any case.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "duet/milp/mip_solver.h"

namespace duet::milp::mip {

/// See the header comment: the round-off slack of the cutoff of an integral objective.
inline constexpr double kIntegralObjectiveMaxSlack = 0.1;
inline constexpr double kIntegralObjectiveRelSlack = 1e-6;

class Incumbent {
 public:
  explicit Incumbent(const MipSolver::Options& opt) : opt_(opt) {}

  [[nodiscard]] bool has() const { return has_; }
  [[nodiscard]] double value() const { return obj_; }  ///< internal objective (+inf without one)
  [[nodiscard]] const std::vector<double>& x() const { return x_; }
  /// Makes x (internal objective obj) the incumbent.
  void set(std::vector<double> x, double obj) {
    has_ = true;
    obj_ = obj;
    x_ = std::move(x);
  }

  /// Options::objective_cutoff in internal form (+inf: none).
  [[nodiscard]] double externalCutoff() const { return ext_cutoff_; }
  void setExternalCutoff(double c) { ext_cutoff_ = c; }
  void setObjectiveIntegral(bool integral) { objective_integral_ = integral; }

  /// max(absolute_gap, relative_gap * |inc|).
  [[nodiscard]] double gapTol(double inc) const {
    return std::max(opt_.absolute_gap, opt_.relative_gap * std::abs(inc));
  }
  /// Nodes whose bound reaches this are pruned (see the header comment).
  [[nodiscard]] double cutoff() const {
    if (!has_) return ext_cutoff_;
    double d = gapTol(obj_);
    if (objective_integral_)
      d = std::max(d, 1.0 - std::min(kIntegralObjectiveMaxSlack,
                                     kIntegralObjectiveRelSlack * std::max(1.0, std::abs(obj_))));
    return std::min(ext_cutoff_, obj_ - d);
  }

 private:
  const MipSolver::Options& opt_;
  bool has_ = false;
  double obj_ = kInf;
  std::vector<double> x_;
  double ext_cutoff_ = kInf;
  bool objective_integral_ = false;
};

}  // namespace duet::milp::mip
