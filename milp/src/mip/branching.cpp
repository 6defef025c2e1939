// duet — pseudo-costs and reliability branching (see branching.h).
#include "mip/branching.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace duet::milp::mip {

void PseudoCosts::init(int n) {
  for (int k = 0; k < 2; ++k) {
    sum_[k].assign(static_cast<std::size_t>(n), 0.0);
    cnt_[k].assign(static_cast<std::size_t>(n), 0);
  }
}

double PseudoCosts::value(int j, int dir) const {
  const int k = dir < 0 ? 0 : 1;
  if (cnt_[k][j] > 0) return sum_[k][j] / cnt_[k][j];
  if (avg_cnt_[k] > 0) return avg_sum_[k] / avg_cnt_[k];
  return 1.0;
}

void PseudoCosts::record(int k, int j, double g) {
  sum_[k][j] += g;
  cnt_[k][j] += 1;
  avg_sum_[k] += g;
  avg_cnt_[k] += 1;
}

void PseudoCosts::update(const Node& node, double obj) {
  if (node.branch_col < 0) return;
  const int k = node.branch_dir < 0 ? 0 : 1;
  const double unit = node.branch_dir < 0 ? node.branch_frac : 1.0 - node.branch_frac;
  if (unit <= kMinBranchFraction) return;
  record(k, node.branch_col, std::max(0.0, obj - node.parent_obj) / unit);
}

bool Brancher::downFirst(int j, double xv) const {
  const double f = xv - std::floor(xv);
  return !(f * psc_.value(j, -1) > (1 - f) * psc_.value(j, +1));
}

int Brancher::mostFractional(const std::vector<double>& x, const std::vector<int>& frac) const {
  int best = frac.front();
  double bd = -1.0;
  for (int j : frac) {
    const double f = x[j] - std::floor(x[j]);
    const double d = std::min(f, 1 - f);
    if (d > bd + kScoreTieTolerance) {
      bd = d;
      best = j;
    }
  }
  return best;
}

namespace {

double score(double down_gain, double up_gain) {
  return std::max(down_gain, kScoreGainFloor) * std::max(up_gain, kScoreGainFloor);
}

}  // namespace

double Brancher::predictedScore(int j, double xj) const {
  const double f = xj - std::floor(xj);
  return score(f * psc_.value(j, -1), (1 - f) * psc_.value(j, +1));
}

bool Brancher::strongBranchingAllowed(const Node& node, std::int64_t sub_mip_iterations) const {
  const MipSolver::Options& opt = ctx_.opt;
  if (node.depth > opt.strong_branch_max_depth) return false;
  // strong-branching effort stays below a fraction of the other LP work
  const double other = static_cast<double>(ctx_.stats.lp_iterations - sb_iterations_ - sub_mip_iterations);
  return !(static_cast<double>(sb_iterations_) >
           opt.strong_branch_effort * other +
               kStrongBranchStartNodes * opt.strong_branch_iterations * opt.strong_branch_candidates);
}

Brancher::Decision Brancher::choose(Node& node, const LpResult& r, const std::vector<int>& frac,
                                    double cutoff, std::int64_t sub_mip_iterations) {
  Decision d;
  d.down_bound = d.up_bound = r.objective;
  const auto& x = r.solution.x;
  if (ctx_.opt.branching == BranchingRule::kMostFractional) {
    d.col = mostFractional(x, frac);
    return d;
  }
  std::vector<std::pair<double, int>> ranked;
  for (int j : frac) ranked.emplace_back(-predictedScore(j, x[j]), j);
  std::sort(ranked.begin(), ranked.end());
  d.col = ranked.front().second;
  if (!strongBranchingAllowed(node, sub_mip_iterations)) return d;
  const StrongBranching sb = strongBranch(node, r, ranked, cutoff, d);
  if (d.infeasible || d.tightened) {
    d.col = -1;
    return d;
  }
  // re-rank with the updated pseudo-costs; a strong-branched winner keeps its exact bounds
  double best_score = -1.0;
  for (int j : frac) {
    const double s = predictedScore(j, x[j]);
    if (s > best_score + kScoreTieTolerance) {
      best_score = s;
      d.col = j;
    }
  }
  if (sb.col >= 0 && sb.score >= best_score * kStrongBranchKeepRatio) {
    d.col = sb.col;
    d.down_bound = sb.down_bound;
    d.up_bound = sb.up_bound;
  }
  return d;
}

Brancher::StrongBranching Brancher::strongBranch(Node& node, const LpResult& r,
                                                 const std::vector<std::pair<double, int>>& ranked,
                                                 double cutoff, Decision& d) {
  const MipSolver::Options& opt = ctx_.opt;
  const auto& x = r.solution.x;
  StrongBranching best;
  best.down_bound = best.up_bound = r.objective;
  bool used = false;
  {
    const LpRelaxation::IterationLimit limit(lp_, opt.strong_branch_iterations);
    const std::vector<double>& lb = lp_.lower();
    const std::vector<double>& ub = lp_.upper();
    int done = 0;
    for (const auto& [negs, j] : ranked) {
      if (done >= opt.strong_branch_candidates) break;
      if (std::min(psc_.count(0, j), psc_.count(1, j)) >= opt.reliability) continue;
      if (ctx_.stop()) break;
      ++done;
      used = true;
      const double f = x[j] - std::floor(x[j]);
      double obj[2];
      bool infeas[2];
      bool exact[2];
      for (int k = 0; k < 2; ++k) {
        if (k == 0)
          lp_.setColBounds(j, lb[j], std::floor(x[j]));
        else
          lp_.setColBounds(j, std::ceil(x[j]), ub[j]);
        LpResult s = lp_.solve();  // warm from the last basis: dual feasible for every bound choice
        ctx_.stats.lp_iterations += s.iterations;
        sb_iterations_ += s.iterations;
        ++ctx_.stats.strong_branch_lps;
        lp_.setColBounds(j, lb[j], ub[j]);
        const bool solved = s.status == LpStatus::kOptimal || s.status == LpStatus::kIterationLimit;
        infeas[k] =
            s.status == LpStatus::kInfeasible || (s.status == LpStatus::kOptimal && s.objective >= cutoff);
        exact[k] = s.status == LpStatus::kOptimal;
        obj[k] = solved ? std::max(s.objective, r.objective) : r.objective;
        if (!infeas[k] && solved) psc_.record(k, j, (obj[k] - r.objective) / (k == 0 ? f : 1 - f));
      }
      if (infeas[0] && infeas[1]) {
        d.infeasible = true;
        break;
      }
      if (infeas[0] || infeas[1]) {
        // the other direction only
        if (infeas[0])
          node.changes.push_back({j, std::ceil(x[j]), ub[j]});
        else
          node.changes.push_back({j, lb[j], std::floor(x[j])});
        d.tightened = true;
        break;
      }
      const double sc = score(obj[0] - r.objective, obj[1] - r.objective);
      if (sc > best.score) {
        best.score = sc;
        best.col = j;
        best.down_bound = exact[0] ? obj[0] : r.objective;
        best.up_bound = exact[1] ? obj[1] : r.objective;
      }
    }
  }
  // back to the node's optimal basis: the child processed next starts from it
  if (used && r.solution.basis.row_status.size() == lp_.rows().size()) lp_.setBasis(r.solution.basis);
  return best;
}

}  // namespace duet::milp::mip
