// duet — cutting planes of the branch-and-cut search (internal): generation,
// selection, aging and clean-up of the cuts in the LP relaxation. The cut
// math is in cuts.h.
//
// A cut round at the root: Gomory mixed-integer cuts from the optimal tableau
// (before any row change), lifted knapsack covers and c-MIR on single model
// rows, aggregated c-MIR (variable-bound substitution), then the handlers'
// separate(). The generic cuts are selected by efficacy (violation / ||a||,
// at least Options::min_cut_efficacy) and parallelism (|cos| of two selected
// cuts at most Options::max_parallelism), at most max_cuts_per_round of them.
// At tree nodes only the handlers separate. A cut that stays slack (basic)
// for more than cut_age_limit rounds leaves the LP; when the root rounds end,
// every cut slack at the root optimum leaves it too.
#pragma once

#include <cstddef>
#include <vector>

#include "mip/cuts.h"
#include "mip/lp_relaxation.h"
#include "mip/probing.h"
#include "mip/search_types.h"

namespace duet::milp::mip {

/// Basic integer columns with min(f, 1 - f) below this are no Gomory candidates.
inline constexpr double kGomoryMinFractionality = 0.01;

/// Implied bound cuts (probing) added per root round at most.
inline constexpr int kMaxImpliedBoundCutsPerRound = 500;

/// Implied bound cuts added at one tree node (per round) at most, and in the whole tree.
inline constexpr int kMaxImpliedBoundCutsPerNode = 20;
inline constexpr int kMaxTreeImpliedBoundCuts = 2000;

/// Generic cuts may have max_cut_density * n + this many entries.
inline constexpr int kCutLengthSlack = 10;

class CutPool {
 public:
  CutPool(SearchContext& ctx, LpRelaxation& lp) : ctx_(ctx), lp_(lp) {}

  /// Takes the model rows from the freshly loaded LP (before any cut) and the
  /// implied column bounds of presolve (used only for c-MIR's bound
  /// substitution) and probing's implied bounds (separated as cuts at the
  /// root), and finds the variable bounds for aggregated c-MIR (two-term
  /// rows first, then implied bounds of the form x <= c y or x >= c y).
  void init(std::vector<double> implied_lb, std::vector<double> implied_ub,
            std::vector<ImpliedBound> probed = {});

  struct RoundResult {
    int added = 0;           ///< rows added to the LP (generic cuts and handler rows)
    bool root_cuts = false;  ///< generic root cuts among them
  };
  /// One separation round at the LP optimum r of `node` (round: its index at the node).
  RoundResult round(const LpResult& r, Node& node, int round);
  /// Deletes the cuts that are slack at the root optimum r; returns how many.
  int cleanupRootCuts(const LpResult& r);

 private:
  int gomoryCuts(const LpResult& r, std::vector<Cut>& out);
  void coverAndMirCuts(const std::vector<double>& x, std::vector<Cut>& out);
  /// Violated implied bound cuts of probing.
  void impliedBoundCuts(const std::vector<double>& x, std::vector<Cut>& out) const;
  /// The handlers' separate(); local rows of a tree node go to node->local_rows.
  int separateHandlers(const std::vector<double>& x, double obj, int depth, int round, bool root, Node* node);
  /// Indices of the candidates to add, best efficacy first, at most max_cuts
  /// (with check_parallelism: none nearly parallel to one chosen before).
  std::vector<std::size_t> select(const std::vector<Cut>& cand, const std::vector<double>& x,
                                  bool check_parallelism, int max_cuts) const;
  void ageCuts(const LpResult& r);
  int maxCutLength() const { return static_cast<int>(ctx_.opt.max_cut_density * ctx_.n) + kCutLengthSlack; }

  SearchContext& ctx_;
  LpRelaxation& lp_;
  /// Bounds implied by the rows (presolve), for bound substitution in c-MIR
  /// only: the LP keeps the global bounds (implied bounds make it more degenerate).
  std::vector<double> implied_lb_, implied_ub_;
  // aggregated c-MIR: the model rows and variable bounds
  std::vector<SparseRow> model_rows_;
  std::vector<double> model_lower_, model_upper_;
  std::vector<VariableBound> vlb_, vub_;
  std::vector<ImpliedBound> probed_;
  int tree_implied_added_ = 0;  ///< implied bound cuts added at tree nodes so far
};

}  // namespace duet::milp::mip
