#include "detail/basis_factor.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>

namespace duet::milp::detail {

namespace {
constexpr double kSingularPivot = 1e-11;  // |U(k,k)| below this (KLU row-scaled) = dependent column
constexpr double kEtaDrop = 1e-14;        // eta entries below this are dropped
// A solve goes the hypersparse way while its right-hand side, and the rows of
// the blocks it reaches, stay below m / kSparseDivisor.
constexpr int kSparseDivisor = 10;
constexpr int kSkipAfterDense = 4;
// Below this many rows KLU's dense-vector solve is as fast (measured on bell3a's
// 123-row node LPs: the hypersparse path cost 8 % more there).
constexpr int kMinSparseRows = 300;
constexpr int kMaxFtranMany = 8;  // right-hand sides of one ftranMany call
}  // namespace

BasisFactor::BasisFactor() {
  klu_defaults(&common_);
  common_.halt_if_singular = 0;
  common_.scale = 2;  // max-row scaling, makes the singular-pivot threshold relative
}

BasisFactor::~BasisFactor() { freeFactors(); }

void BasisFactor::freeFactors() {
  if (numeric_ != nullptr) klu_free_numeric(&numeric_, &common_);
  if (symbolic_ != nullptr) klu_free_symbolic(&symbolic_, &common_);
  numeric_ = nullptr;
  symbolic_ = nullptr;
}

void BasisFactor::invalidate() {
  freeFactors();
  have_sparse_ = false;
  eta_row_.clear();
  eta_pivot_.clear();
  eta_start_.assign(1, 0);
  eta_index_.clear();
  eta_value_.clear();
}

std::vector<BasisFactor::Singular> BasisFactor::factorize(const ColumnSource& cols,
                                                          const std::vector<int>& basis) {
  invalidate();
  m_ = cols.m;
  std::vector<Singular> bad;
  if (m_ == 0) return bad;
  bstart_.assign(static_cast<std::size_t>(m_) + 1, 0);
  bindex_.clear();
  bvalue_.clear();
  for (int p = 0; p < m_; ++p) {
    const int v = basis[p];
    if (v < cols.n) {
      for (int k = (*cols.start)[v]; k < (*cols.start)[v + 1]; ++k) {
        bindex_.push_back((*cols.index)[k]);
        bvalue_.push_back((*cols.value)[k]);
      }
    } else {
      bindex_.push_back(v - cols.n);
      bvalue_.push_back(-1.0);
    }
    bstart_[p + 1] = static_cast<int>(bindex_.size());
  }
  symbolic_ = klu_analyze(m_, bstart_.data(), bindex_.data(), &common_);
  if (symbolic_ != nullptr)
    numeric_ = klu_factor(bstart_.data(), bindex_.data(), bvalue_.data(), symbolic_, &common_);
  if (symbolic_ == nullptr || numeric_ == nullptr) {
    // Out of memory or a structurally hopeless matrix: report every position
    // against its own row so that the caller falls back to logicals.
    freeFactors();
    for (int p = 0; p < m_; ++p) bad.push_back({p, p});
    return bad;
  }
  const auto* udiag = static_cast<const double*>(numeric_->Udiag);
  for (int k = 0; k < m_; ++k) {
    if (!(std::abs(udiag[k]) > kSingularPivot)) bad.push_back({symbolic_->Q[k], numeric_->Pnum[k]});
  }
  if (!bad.empty()) {
    freeFactors();
    return bad;
  }
  have_sparse_ = m_ >= kMinSparseRows && extractFactors();
  return bad;
}

bool BasisFactor::extractFactors() {
  const int m = m_;
  const int lnz = numeric_->lnz, unz = numeric_->unz, nzoff = numeric_->nzoff, nb = symbolic_->nblocks;
  lp_.resize(static_cast<std::size_t>(m) + 1);
  li_.resize(static_cast<std::size_t>(lnz));
  lx_.resize(static_cast<std::size_t>(lnz));
  up_.resize(static_cast<std::size_t>(m) + 1);
  ui_.resize(static_cast<std::size_t>(unz));
  ux_.resize(static_cast<std::size_t>(unz));
  fp_.resize(static_cast<std::size_t>(m) + 1);
  fi_.resize(static_cast<std::size_t>(nzoff));
  fx_.resize(static_cast<std::size_t>(nzoff));
  p_.resize(static_cast<std::size_t>(m));
  q_.resize(static_cast<std::size_t>(m));
  rs_.resize(static_cast<std::size_t>(m));
  r_.resize(static_cast<std::size_t>(nb) + 1);
  if (!klu_extract(numeric_, symbolic_, lp_.data(), li_.data(), lx_.data(), up_.data(), ui_.data(),
                   ux_.data(), fp_.data(), fi_.data(), fx_.data(), p_.data(), q_.data(), rs_.data(),
                   r_.data(), &common_))
    return false;
  // The diagonal of U apart, and L and U without their diagonals.
  udiag_.assign(static_cast<std::size_t>(m), 1.0);
  auto strip = [&](std::vector<int>& pp, std::vector<int>& ii, std::vector<double>& xx, bool keep_diag) {
    int at = 0;
    for (int j = 0; j < m; ++j) {
      const int begin = pp[j], end = pp[j + 1];
      pp[j] = at;
      for (int q = begin; q < end; ++q) {
        if (ii[q] == j) {
          if (keep_diag) udiag_[j] = xx[q];
          continue;
        }
        ii[at] = ii[q];
        xx[at] = xx[q];
        ++at;
      }
    }
    pp[m] = at;
  };
  strip(lp_, li_, lx_, false);
  strip(up_, ui_, ux_, true);
  pinv_.resize(static_cast<std::size_t>(m));
  qinv_.resize(static_cast<std::size_t>(m));
  for (int k = 0; k < m; ++k) {
    pinv_[p_[k]] = k;
    qinv_[q_[k]] = k;
  }
  block_of_.resize(static_cast<std::size_t>(m));
  for (int b = 0; b < nb; ++b)
    for (int k = r_[b]; k < r_[b + 1]; ++k) block_of_[k] = b;
  // F by rows, for the transposed solve.
  ftp_.assign(static_cast<std::size_t>(m) + 1, 0);
  for (int q = 0; q < nzoff; ++q) ++ftp_[fi_[q] + 1];
  for (int k = 0; k < m; ++k) ftp_[k + 1] += ftp_[k];
  ftj_.resize(static_cast<std::size_t>(nzoff));
  ftx_.resize(static_cast<std::size_t>(nzoff));
  std::vector<int> next(ftp_.begin(), ftp_.end() - 1);
  for (int j = 0; j < m; ++j)
    for (int q = fp_[j]; q < fp_[j + 1]; ++q) {
      const int at = next[fi_[q]]++;
      ftj_[at] = j;
      ftx_[at] = fx_[q];
    }
  work_.assign(static_cast<std::size_t>(m), 0.0);
  reached_.assign(static_cast<std::size_t>(nb), 0);
  return true;
}

// Solves B x = rhs (transpose: B^T x = rhs) in place when rhs is sparse enough;
// false (rhs untouched) otherwise.
bool BasisFactor::sparseSolve(std::vector<double>& rhs, bool transpose) const {
  // After a dense solve of this kind the next kSkipAfterDense go straight to KLU.
  int& skip = skip_[transpose ? 1 : 0];
  if (skip > 0) {
    --skip;
    return false;
  }
  if (!sparseSolveNow(rhs, transpose)) {
    skip = kSkipAfterDense;
    return false;
  }
  ++sparse_solves_;
  return true;
}

// work[idx[q]] -= val[q] * work[k] for the entries q of F (by columns: FTRAN) or of
// F by rows (BTRAN) at the indices k of one solved block [k1, k2).
void BasisFactor::scatterOffDiagonal(int k1, int k2, const std::vector<int>& ptr, const std::vector<int>& idx,
                                     const std::vector<double>& val) const {
  for (int k = k1; k < k2; ++k) {
    const double wk = work_[k];
    if (wk == 0.0) continue;
    for (int q = ptr[k]; q < ptr[k + 1]; ++q) work_[idx[q]] -= val[q] * wk;
  }
}

bool BasisFactor::sparseSolveNow(std::vector<double>& rhs, bool transpose) const {
  const int m = m_;
  const int limit = m / kSparseDivisor;
  inputs_.clear();
  for (int i = 0; i < m; ++i)
    if (rhs[i] != 0.0) {
      inputs_.push_back(i);
      if (static_cast<int>(inputs_.size()) > limit) return false;
    }
  // Symbolic pass: the blocks reached from the inputs' blocks through F (towards
  // lower blocks in the FTRAN, higher ones in the transposed solve).
  blocks_.clear();
  int rows = 0;
  bool too_big = false;
  auto reach = [&](int b) {
    if (reached_[b]) return;
    reached_[b] = 1;
    blocks_.push_back(b);
    rows += r_[b + 1] - r_[b];
  };
  for (int i : inputs_) reach(block_of_[transpose ? qinv_[i] : pinv_[i]]);
  for (std::size_t t = 0; t < blocks_.size() && !too_big; ++t) {
    const int b = blocks_[t];
    for (int k = r_[b]; k < r_[b + 1]; ++k) {
      if (transpose) {
        for (int q = ftp_[k]; q < ftp_[k + 1]; ++q) reach(block_of_[ftj_[q]]);
      } else {
        for (int q = fp_[k]; q < fp_[k + 1]; ++q) reach(block_of_[fi_[q]]);
      }
    }
    if (rows > limit) too_big = true;
  }
  if (too_big) {
    for (int b : blocks_) reached_[b] = 0;
    return false;
  }
  // Numeric pass, in block order.
  if (transpose) {
    for (int l : inputs_) {
      work_[qinv_[l]] = rhs[l];
      rhs[l] = 0.0;
    }
    std::sort(blocks_.begin(), blocks_.end());
    for (int b : blocks_) {
      const int k1 = r_[b], k2 = r_[b + 1];
      if (k2 - k1 == 1) {
        work_[k1] /= udiag_[k1];
      } else {
        // U_b^T y = v (forward), then L_b^T w = y (backward), by dot products.
        for (int j = k1; j < k2; ++j) {
          double v = work_[j];
          for (int q = up_[j]; q < up_[j + 1]; ++q) v -= ux_[q] * work_[ui_[q]];
          work_[j] = v / udiag_[j];
        }
        for (int j = k2 - 1; j >= k1; --j) {
          double v = work_[j];
          for (int q = lp_[j]; q < lp_[j + 1]; ++q) v -= lx_[q] * work_[li_[q]];
          work_[j] = v;
        }
      }
      scatterOffDiagonal(k1, k2, ftp_, ftj_, ftx_);
    }
    for (int b : blocks_) {
      reached_[b] = 0;
      for (int k = r_[b]; k < r_[b + 1]; ++k) {
        rhs[p_[k]] = work_[k] / rs_[k];
        work_[k] = 0.0;
      }
    }
  } else {
    for (int i : inputs_) {
      work_[pinv_[i]] = rhs[i] / rs_[pinv_[i]];
      rhs[i] = 0.0;
    }
    std::sort(blocks_.begin(), blocks_.end(), std::greater<>());
    for (int b : blocks_) {
      const int k1 = r_[b], k2 = r_[b + 1];
      if (k2 - k1 == 1) {
        work_[k1] /= udiag_[k1];
      } else {
        // L_b y = c (forward), then U_b z = y (backward), by columns.
        for (int j = k1; j < k2; ++j) {
          const double yj = work_[j];
          if (yj == 0.0) continue;
          for (int q = lp_[j]; q < lp_[j + 1]; ++q) work_[li_[q]] -= lx_[q] * yj;
        }
        for (int j = k2 - 1; j >= k1; --j) {
          const double zj = work_[j] / udiag_[j];
          work_[j] = zj;
          if (zj == 0.0) continue;
          for (int q = up_[j]; q < up_[j + 1]; ++q) work_[ui_[q]] -= ux_[q] * zj;
        }
      }
      scatterOffDiagonal(k1, k2, fp_, fi_, fx_);
    }
    for (int b : blocks_) {
      reached_[b] = 0;
      for (int k = r_[b]; k < r_[b + 1]; ++k) {
        rhs[q_[k]] = work_[k];
        work_[k] = 0.0;
      }
    }
  }
  return true;
}

void BasisFactor::ftran(std::vector<double>& rhs) const {
  if (m_ == 0) return;
  if (have_sparse_ && sparseSolve(rhs, false)) {
    applyEtas(rhs);
    return;
  }
  klu_solve(symbolic_, numeric_, m_, 1, rhs.data(), const_cast<klu_common*>(&common_));
  applyEtas(rhs);
}

void BasisFactor::ftranMany(std::vector<double>* const* rhs, int count) const {
  if (m_ == 0 || count == 0) return;
  if (count > kMaxFtranMany) throw std::logic_error("BasisFactor::ftranMany: too many right-hand sides");
  if (count == 1) {
    ftran(*rhs[0]);
    return;
  }
  // The sparse right-hand sides are solved on their own, the others together.
  std::vector<double>* dense[kMaxFtranMany];
  int nd = 0;
  for (int c = 0; c < count; ++c) {
    if (have_sparse_ && sparseSolve(*rhs[c], false))
      applyEtas(*rhs[c]);
    else
      dense[nd++] = rhs[c];
  }
  if (nd == 0) return;
  if (nd == 1) {
    klu_solve(symbolic_, numeric_, m_, 1, dense[0]->data(), const_cast<klu_common*>(&common_));
    applyEtas(*dense[0]);
    return;
  }
  rhs = dense;
  count = nd;
  const auto m = static_cast<std::size_t>(m_);
  pack_.resize(m * static_cast<std::size_t>(count));
  for (int c = 0; c < count; ++c)
    std::copy(rhs[c]->begin(), rhs[c]->end(), pack_.begin() + static_cast<std::ptrdiff_t>(m * c));
  klu_solve(symbolic_, numeric_, m_, count, pack_.data(), const_cast<klu_common*>(&common_));
  for (int c = 0; c < count; ++c) {
    std::copy(pack_.begin() + static_cast<std::ptrdiff_t>(m * c),
              pack_.begin() + static_cast<std::ptrdiff_t>(m * (c + 1)), rhs[c]->begin());
    applyEtas(*rhs[c]);
  }
}

void BasisFactor::applyEtas(std::vector<double>& rhs) const {
  const int ne = numUpdates();
  for (int e = 0; e < ne; ++e) {
    const int r = eta_row_[e];
    const double yr = rhs[r] / eta_pivot_[e];
    rhs[r] = yr;
    if (yr == 0.0) continue;
    for (int k = eta_start_[e]; k < eta_start_[e + 1]; ++k) rhs[eta_index_[k]] -= eta_value_[k] * yr;
  }
}

void BasisFactor::btran(std::vector<double>& rhs) const {
  if (m_ == 0) return;
  for (int e = numUpdates() - 1; e >= 0; --e) {
    const int r = eta_row_[e];
    double s = rhs[r];
    for (int k = eta_start_[e]; k < eta_start_[e + 1]; ++k) s -= eta_value_[k] * rhs[eta_index_[k]];
    rhs[r] = s / eta_pivot_[e];
  }
  if (have_sparse_ && sparseSolve(rhs, true)) return;
  klu_tsolve(symbolic_, numeric_, m_, 1, rhs.data(), const_cast<klu_common*>(&common_));
}

void BasisFactor::update(int r, const std::vector<double>& alpha) {
  eta_row_.push_back(r);
  eta_pivot_.push_back(alpha[r]);
  for (int i = 0; i < m_; ++i) {
    if (i != r && std::abs(alpha[i]) > kEtaDrop) {
      eta_index_.push_back(i);
      eta_value_.push_back(alpha[i]);
    }
  }
  eta_start_.push_back(static_cast<int>(eta_index_.size()));
}

}  // namespace duet::milp::detail
