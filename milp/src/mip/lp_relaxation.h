// duet — the LP relaxation of the branch-and-cut search (internal).
//
// One DualSimplex object holds the relaxation for the whole search: the
// presolved model rows, then the global cuts and lazy rows, then the local
// rows of the node being processed (always last, so that they can be removed
// without touching the others). A mirror of the rows (LpRow) is kept on the
// search side for the cut generators and the sub-MIPs. The column bounds in the
// LP are those of the current node (lower() / upper()).
//
// The node LP is given the search's termination (SearchContext::term) and a
// time limit capped by the time that remains, so that a stop request also ends
// a long simplex solve.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "duet/milp/dual_simplex.h"
#include "mip/search_types.h"

namespace duet::milp::mip {

class LpRelaxation {
 public:
  explicit LpRelaxation(SearchContext& ctx) : ctx_(ctx) {}

  /// Loads ctx.work (rows and global bounds) into a new LP with the options
  /// ctx.opt.lp and the search's termination; `start_basis` is used when it
  /// is not null.
  void load(const Basis* start_basis);

  [[nodiscard]] const std::vector<LpRow>& rows() const { return rows_; }
  [[nodiscard]] std::vector<LpRow>& rows() { return rows_; }
  [[nodiscard]] int numLocal() const { return num_local_; }
  /// Rows before the local rows (model rows, cuts, global lazy rows).
  [[nodiscard]] std::size_t numGlobal() const { return rows_.size() - static_cast<std::size_t>(num_local_); }
  [[nodiscard]] const std::vector<double>& lower() const { return cur_lb_; }
  [[nodiscard]] const std::vector<double>& upper() const { return cur_ub_; }
  [[nodiscard]] DualSimplex& lp() { return lp_; }

  /// Appends a row to the LP and the mirror; returns its LP index.
  int addRow(const SparseRow& r, double lo, double up, RowKind kind);
  /// Appends a global row (a lazy row unless told), before the local rows.
  void addGlobalRow(const ConstraintRow& r, RowKind kind = RowKind::kLazy);
  /// Sets the columns whose bounds differ from the LP's.
  void setBounds(const std::vector<double>& lb, const std::vector<double>& ub);
  void setColBounds(int j, double lb, double ub) { lp_.setColBounds(j, lb, ub); }
  void removeLocalRows();
  /// Makes `rows` the local rows of the LP (nothing to do when they already are).
  void installLocalRows(const std::shared_ptr<const RowList>& rows);
  [[nodiscard]] const std::shared_ptr<const RowList>& localRows() const { return local_rows_; }
  /// Deletes rows (ascending indices, no local rows in the LP) from the LP and the mirror.
  void deleteRows(const std::vector<int>& del);

  /// A stored basis over the columns and a prefix of the rows: the rows it
  /// does not cover start basic. Ignored when its column count differs.
  void restoreBasis(const Basis& stored);
  /// `b` exactly when its sizes fit the LP, else as restoreBasis.
  void resetBasis(const Basis& b);
  void setBasis(const Basis& b) { lp_.setBasis(b); }
  [[nodiscard]] Basis basis() const { return lp_.basis(); }

  /// The node LP: warm from the current basis, time limit capped by the
  /// remaining time, one retry from the slack basis after a numerical failure
  /// or the iteration limit. Counts the iterations in ctx.stats.
  LpResult solveNode();
  /// A plain solve from the current basis (the caller counts the iterations).
  LpResult solve() { return lp_.solve(); }

  /// Sets the LP's iteration limit for its lifetime, then restores the old one.
  class IterationLimit {
   public:
    IterationLimit(LpRelaxation& lp, std::int64_t limit)
        : lp_(lp.lp_), saved_(lp.lp_.options().iteration_limit) {
      lp_.options().iteration_limit = limit;
    }
    ~IterationLimit() { lp_.options().iteration_limit = saved_; }
    IterationLimit(const IterationLimit&) = delete;
    IterationLimit& operator=(const IterationLimit&) = delete;

   private:
    DualSimplex& lp_;
    std::int64_t saved_;
  };

 private:
  bool rowIsIntegral(const SparseRow& r) const;

  SearchContext& ctx_;
  DualSimplex lp_;
  std::vector<LpRow> rows_;  ///< mirror of the LP rows
  int num_local_ = 0;
  std::shared_ptr<const RowList> local_rows_;
  std::vector<double> cur_lb_, cur_ub_;  ///< bounds in the LP
};

}  // namespace duet::milp::mip
