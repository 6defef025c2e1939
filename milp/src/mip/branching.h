// duet — branching of the branch-and-cut search (internal): pseudo-costs and
// reliability branching.
//
// Pseudo-cost of column j in direction d (down / up): the mean objective gain
// per unit of fractionality observed when branching on j in direction d,
//     psi_j^d = (1 / #obs) sum (z_child - z_parent) / f,   f = frac(x_j) down, 1 - frac(x_j) up;
// a column without observations in d takes the mean over all columns, or 1.
// Score of a candidate: max(q_down, 1e-6) * max(q_up, 1e-6) with q the
// predicted (or strong-branched) gains (Achterberg, Koch and Martin 2005,
// "Branching rules revisited").
//
// Reliability branching: among the best-scored candidates, those with fewer
// than Options::reliability observations in a direction are strong-branched
// (both child LPs with an iteration limit, warm from the node's basis); their
// gains enter the pseudo-costs. A child that is infeasible or reaches the
// cutoff fixes the other direction at the node (or prunes it when both are).
// Strong branching pauses while its iterations exceed
// Options::strong_branch_effort times the other LP work (plus a start budget).
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "mip/lp_relaxation.h"
#include "mip/search_types.h"

namespace duet::milp::mip {

/// Floor of a predicted gain in the product score (so that a zero gain in one
/// direction does not zero the score).
inline constexpr double kScoreGainFloor = 1e-6;
/// A score must beat the best by more than this to replace it (ties keep the first).
inline constexpr double kScoreTieTolerance = 1e-12;
/// The strong-branched winner is kept when its score is at least this times
/// the best pseudo-cost score after the updates.
inline constexpr double kStrongBranchKeepRatio = 0.999;
/// Start budget of strong branching: this many nodes' worth of strong-branching LPs
/// (strong_branch_candidates * strong_branch_iterations each) before strong_branch_effort applies.
inline constexpr double kStrongBranchStartNodes = 10.0;
/// Fractionalities at most this give no pseudo-cost observation.
inline constexpr double kMinBranchFraction = 1e-9;

class PseudoCosts {
 public:
  void init(int n);
  /// psi_j^dir (dir < 0: down, else up).
  [[nodiscard]] double value(int j, int dir) const;
  /// Observations of column j in direction k (0 down, 1 up).
  [[nodiscard]] int count(int k, int j) const { return cnt_[k][j]; }
  /// Adds an observed gain per unit g of column j in direction k (0 down, 1 up).
  void record(int k, int j, double g);
  /// The observation of a child: its LP objective against its parent's.
  void update(const Node& node, double obj);

 private:
  std::vector<double> sum_[2];
  std::vector<int> cnt_[2];
  double avg_sum_[2] = {0, 0};
  int avg_cnt_[2] = {0, 0};
};

class Brancher {
 public:
  Brancher(SearchContext& ctx, LpRelaxation& lp) : ctx_(ctx), lp_(lp) {}

  void init(int n) { psc_.init(n); }
  [[nodiscard]] PseudoCosts& pseudoCosts() { return psc_; }
  [[nodiscard]] const PseudoCosts& pseudoCosts() const { return psc_; }

  struct Decision {
    int col = -1;               ///< column to branch on (-1 with infeasible or tightened)
    bool infeasible = false;    ///< strong branching proved the node infeasible
    bool tightened = false;     ///< one direction was cut off: its bound change is appended to node.changes
    double down_bound = -kInf;  ///< child bounds (exact when the winner was strong-branched)
    double up_bound = -kInf;
  };
  /// The branching column for the node's LP optimum r with fractional integer
  /// columns frac (not empty). `cutoff` prunes strong-branching children;
  /// `sub_mip_iterations` are left out of the LP work that bounds strong branching.
  Decision choose(Node& node, const LpResult& r, const std::vector<int>& frac, double cutoff,
                  std::int64_t sub_mip_iterations);
  /// Whether the down child of a branch on column j at value xv is preferred
  /// (the smaller predicted gain).
  [[nodiscard]] bool downFirst(int j, double xv) const;

 private:
  /// The best strong-branched candidate (col -1: none).
  struct StrongBranching {
    int col = -1;
    double score = -1.0;
    double down_bound = -kInf;
    double up_bound = -kInf;
  };
  int mostFractional(const std::vector<double>& x, const std::vector<int>& frac) const;
  /// The pseudo-cost score of branching on column j at value xj.
  [[nodiscard]] double predictedScore(int j, double xj) const;
  /// Depth and effort limits of strong branching.
  [[nodiscard]] bool strongBranchingAllowed(const Node& node, std::int64_t sub_mip_iterations) const;
  /// Strong branching on the unreliable candidates among the best `ranked`
  /// (by score, best first); sets d.infeasible or d.tightened (with the bound
  /// change appended to node.changes) when a child is cut off.
  StrongBranching strongBranch(Node& node, const LpResult& r,
                               const std::vector<std::pair<double, int>>& ranked, double cutoff, Decision& d);

  SearchContext& ctx_;
  LpRelaxation& lp_;
  PseudoCosts psc_;
  std::int64_t sb_iterations_ = 0;  ///< simplex iterations spent in strong branching
};

}  // namespace duet::milp::mip
