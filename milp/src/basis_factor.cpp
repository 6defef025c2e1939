#include "detail/basis_factor.h"

#include <algorithm>
#include <cmath>

namespace duet::milp::detail {

namespace {
constexpr double kSingularPivot = 1e-11;  // |U(k,k)| below this (KLU row-scaled) = dependent column
constexpr double kEtaDrop = 1e-14;        // eta entries below this are dropped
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
  if (!bad.empty()) freeFactors();
  return bad;
}

void BasisFactor::ftran(std::vector<double>& rhs) const {
  if (m_ == 0) return;
  klu_solve(symbolic_, numeric_, m_, 1, rhs.data(), const_cast<klu_common*>(&common_));
  applyEtas(rhs);
}

void BasisFactor::ftranMany(std::vector<double>* const* rhs, int count) const {
  if (m_ == 0 || count == 0) return;
  if (count == 1) {
    ftran(*rhs[0]);
    return;
  }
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
