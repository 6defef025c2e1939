// duet — LU factorisation of a simplex basis with product-form updates (internal).
//
// B is m x m, column p is column basis[p] of [A -I] (A scaled, CSC). B0 = the
// basis at the last refactorisation is factorised by KLU (AMD ordering, BTF,
// partial pivoting); every later basis change at position r with the entering
// column's FTRAN result alpha = B^-1 a_q appends an eta matrix
//     E = I - (alpha - e_r) e_r^T / alpha_r,   B_new^-1 = E B^-1,
// stored sparsely. FTRAN applies B0^-1 then the etas in order, BTRAN the eta
// transposes in reverse order then B0^-T. Cost: one KLU solve plus
// O(sum of eta lengths) per solve.
#pragma once

#include <cstdint>
#include <vector>

#include <klu.h>

namespace duet::milp::detail {

/// Columns of [A -I]: structural k < n from the CSC arrays, logical n + i is -e_i.
struct ColumnSource {
  int m = 0;
  int n = 0;
  const std::vector<int>* start = nullptr;
  const std::vector<int>* index = nullptr;
  const std::vector<double>* value = nullptr;
};

class BasisFactor {
 public:
  BasisFactor();
  ~BasisFactor();
  BasisFactor(const BasisFactor&) = delete;
  BasisFactor& operator=(const BasisFactor&) = delete;

  /// Factorises the basis. Returns the positions p whose column is
  /// (numerically) dependent, paired with a row that no column covers:
  /// the caller replaces basis[p] by the logical of that row and calls again.
  /// Empty result = success.
  struct Singular {
    int position;
    int row;
  };
  std::vector<Singular> factorize(const ColumnSource& cols, const std::vector<int>& basis);

  /// rhs <- B^-1 rhs (dense, size m).
  void ftran(std::vector<double>& rhs) const;
  /// Several FTRANs in one pass over the LU factors (KLU solves up to 4
  /// right-hand sides per sweep). Each vector is dense, size m.
  void ftranMany(std::vector<double>* const* rhs, int count) const;
  /// rhs <- B^-T rhs (dense, size m).
  void btran(std::vector<double>& rhs) const;
  /// Records the basis change at position r; alpha = B^-1 a_q (before the change).
  void update(int r, const std::vector<double>& alpha);
  [[nodiscard]] int numUpdates() const { return static_cast<int>(eta_row_.size()); }
  [[nodiscard]] bool valid() const { return numeric_ != nullptr; }
  /// Solves done the hypersparse way since construction (for tests and probes).
  [[nodiscard]] std::int64_t numSparseSolves() const { return sparse_solves_; }
  void invalidate();

 private:
  void freeFactors();
  int m_ = 0;
  klu_common common_{};
  klu_symbolic* symbolic_ = nullptr;
  klu_numeric* numeric_ = nullptr;
  std::vector<int> bstart_, bindex_;
  std::vector<double> bvalue_;
  // Etas: pivot row, pivot value, then the off-pivot entries eta_start_[k]..eta_start_[k+1).
  std::vector<int> eta_row_;
  std::vector<double> eta_pivot_;
  std::vector<int> eta_start_{0};
  std::vector<int> eta_index_;
  std::vector<double> eta_value_;
  void applyEtas(std::vector<double>& rhs) const;
  mutable std::vector<double> pack_;

  // Hypersparse solves over the factors of the last factorisation, extracted
  // from KLU (klu_extract): in the permuted space M = L U + F with L and U
  // block diagonal (the blocks of the block triangular form) and F the entries
  // above the diagonal blocks; M(k, l) = B(P[k], Q[l]) / Rs[P[k]]. A solve
  // whose right-hand side has few nonzeros visits only the blocks it reaches
  // through F (symbolic pass), in block order; a dense one goes to KLU.
  bool extractFactors();
  [[nodiscard]] bool sparseSolve(std::vector<double>& rhs, bool transpose) const;
  [[nodiscard]] bool sparseSolveNow(std::vector<double>& rhs, bool transpose) const;
  void scatterOffDiagonal(int k1, int k2, const std::vector<int>& ptr, const std::vector<int>& idx,
                          const std::vector<double>& val) const;
  mutable std::int64_t sparse_solves_ = 0;
  mutable int skip_[2] = {0, 0};  // FTRAN, BTRAN: solves left to send to KLU after a dense one
  bool have_sparse_ = false;
  std::vector<int> lp_, li_, up_, ui_, fp_, fi_, ftp_, ftj_;
  std::vector<double> lx_, ux_, fx_, ftx_, rs_, udiag_;
  std::vector<int> p_, q_, pinv_, qinv_, r_, block_of_;
  mutable std::vector<double> work_;   // permuted space, zero between solves
  mutable std::vector<char> reached_;  // per block, zero between solves
  mutable std::vector<int> blocks_, inputs_;
};

}  // namespace duet::milp::detail
