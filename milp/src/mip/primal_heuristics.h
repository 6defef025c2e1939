// duet — candidate solutions and primal heuristics of the branch-and-cut
// search (internal; the large-neighbourhood sub-MIPs and the dive rules are in
// heuristics.h).
//
// Every candidate (an integral node-LP point, a heuristic point, the user's
// start solution) goes through tryCandidate: integers rounded to exact values
// (a candidate further than integrality_tol from integral is rejected), the
// model rows and bounds checked at feasibility_tol * max(1, |bound|); a point
// that fails only on rows with continuous columns is polished (the LP over
// the continuous columns with the integers fixed); then every handler's
// check(). Rows a handler returns go to the LP (local ones to the caller).
//
// Heuristics: simple rounding (each fractional integer column rounded in a
// direction without locks, else to the nearest integer), dives (one of each
// of three rules at the root, a rotation of five in the tree, see
// heuristics.h), RENS at the root and RINS in the tree.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <unordered_set>
#include <vector>

#include "mip/branching.h"
#include "mip/heuristics.h"
#include "mip/incumbent.h"
#include "mip/lp_relaxation.h"
#include "mip/search_types.h"

namespace duet::milp::mip {

/// The set of polished integer assignments is cleared when it holds more than this.
inline constexpr std::size_t kPolishedCacheSize = 200000;
/// Polish LPs get max(this, 2 (n + m)) simplex iterations.
inline constexpr std::int64_t kPolishMinIterations = 1000;
/// A candidate feasible within feasibility_tol but not within this times it
/// is polished once more for an honest objective.
inline constexpr double kStrictFeasibilityScale = 1e-3;
/// A candidate must be better than the external cutoff by this relative amount
/// (round-off in the objective).
inline constexpr double kExternalCutoffRelTol = 1e-9;
/// The RINS interval grows at most to this many times rins_frequency.
inline constexpr int kMaxRinsBackoff = 64;
/// Simplex iterations the sub-MIPs may spend before Options::sub_mip_effort applies.
inline constexpr double kSubMipStartBudget = 10000.0;

/// A dive takes at most 2 n + this many steps.
inline constexpr int kDiveStepSlack = 10;

class PrimalHeuristics {
 public:
  /// `on_incumbent(tag)` is called when a candidate becomes the incumbent
  /// (tag 'L' node LP, 'H' heuristic, 'U' user).
  PrimalHeuristics(SearchContext& ctx, LpRelaxation& lp, Incumbent& inc, const PseudoCosts& psc,
                   std::function<void(char)> on_incumbent)
      : ctx_(ctx), lp_(lp), inc_(inc), psc_(psc), on_incumbent_(std::move(on_incumbent)) {}

  /// Full check (model rows, bounds, integrality, handlers). Adds handler rows
  /// to the LP (global; local ones to `local_out` when given). Returns true
  /// when the candidate became the incumbent or was feasible.
  bool tryCandidate(std::vector<double> x, CandidateSource src, int depth, RowList* local_out,
                    bool* rows_added);

  void rounding(const std::vector<double>& x, int depth);
  /// The dives of a node: at the root one of each rule, in the tree the next
  /// rule of the rotation.
  void dives(const LpResult& r, int depth, bool root);
  /// RENS (root) and RINS (tree) on the LP point of a node (heuristics.h).
  void subMips(const LpResult& r, int depth, bool root);

  /// Simplex iterations of the RENS / RINS sub-MIPs so far.
  [[nodiscard]] std::int64_t subMipIterations() const { return sub_iterations_; }

 private:
  /// Rows and bounds within `scale` times the feasibility tolerance, integers exact.
  bool modelFeasible(const std::vector<double>& x, double scale = 1.0) const;
  /// Whether a row over integer columns only is violated (polishing cannot repair it).
  bool pureIntegerRowViolated(const std::vector<double>& x) const;
  /// The LP optimum over the continuous columns with the integer columns
  /// fixed at x's rounded values (the LP is restored afterwards).
  std::optional<std::vector<double>> polish(const std::vector<double>& x);
  /// polish(x) with the integer columns set to x's exact values, when it is feasible.
  std::optional<std::vector<double>> polishedFeasible(const std::vector<double>& x);
  /// The handlers' check(); false when one rejects x (its rows then go to the LP / local_out).
  bool handlersAccept(const std::vector<double>& x, double obj_model, CandidateSource src, int depth,
                      RowList* local_out, bool* rows_added);
  /// Hash of the integer part of x (x's integer entries are exact integers).
  std::uint64_t integerHash(const std::vector<double>& x) const;
  void dive(const LpResult& r0, int depth, DiveRule rule);
  void runSubMip(bool rins, const LpResult& r, int depth);

  SearchContext& ctx_;
  LpRelaxation& lp_;
  Incumbent& inc_;
  const PseudoCosts& psc_;
  std::function<void(char)> on_incumbent_;

  std::uint64_t dive_count_ = 0;  ///< dives in the tree (rotation of the rules)
  /// Integer assignments of heuristic candidates already polished (the
  /// polish LP is not repeated for them; bounded, cleared when full).
  std::unordered_set<std::uint64_t> polished_;
  std::int64_t polish_iterations_ = 0;  ///< simplex iterations spent polishing heuristic points
  std::int64_t sub_iterations_ = 0;     ///< simplex iterations of the RENS / RINS sub-MIPs
  std::int64_t next_rins_node_ = 0;
  int rins_backoff_ = 1;
  std::unordered_set<std::uint64_t> sub_mip_tried_;  ///< restrictions already solved (hash of the fixings)
};

}  // namespace duet::milp::mip
