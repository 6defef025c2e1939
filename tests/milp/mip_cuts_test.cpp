// Validity of the c-MIR cuts (single-row and aggregated with variable-bound
// substitution) on small random fixed-charge models. A cut is valid when no
// mixed-integer feasible point violates it: every binary assignment is
// enumerated and the cut's left-hand side is minimised over the continuous
// columns by the dual simplex (an LP per assignment).
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <catch2/catch.hpp>

#include "duet/milp/dual_simplex.h"
#include "duet/milp/lp_model.h"
#include "mip/cuts.h"
#include "mip/presolve.h"
#include "mip/probing.h"

namespace {

using namespace duet::milp;
using duet::milp::mip::Cut;
using duet::milp::mip::SparseRow;

/// Fixed-charge flow: a small random digraph with supplies and demands, flow
/// x_e in [0, U_e] with x_e <= U_e y_e (y_e binary), equality conservation,
/// cost = flow costs + fixed costs; optionally a budget row over the y.
/// via_copy: the bound row is w_e <= U_e y_e on a copy w_e of the flow
/// (x_e - w_e = 0), so x_e's variable bound is implied, not a row.
LpModel fixedCharge(std::mt19937& rng, int nodes, int arcs, int cap_lo = 3, int cap_hi = 12,
                    bool via_copy = false) {
  std::uniform_int_distribution<int> node(0, nodes - 1), cap(cap_lo, cap_hi), fixed(5, 40), var(1, 6),
      dem(1, 6);
  LpModel m;
  std::vector<std::pair<int, int>> arc;
  while (static_cast<int>(arc.size()) < arcs) {
    const int u = node(rng), v = node(rng);
    if (u == v || std::find(arc.begin(), arc.end(), std::make_pair(u, v)) != arc.end()) continue;
    arc.emplace_back(u, v);
  }
  // balance: node 0 supplies, the others demand d_v
  std::vector<double> b(static_cast<std::size_t>(nodes), 0.0);
  double total = 0.0;
  for (int v = 1; v < nodes; ++v) {
    b[v] = -dem(rng);
    total -= b[v];
  }
  b[0] = total;
  for (int v = 0; v < nodes; ++v) m.addRow(-b[v], -b[v], {}, {});  // inflow - outflow = -b_v
  const int first_vub = nodes;
  for (int e = 0; e < arcs; ++e) m.addRow(-kInf, 0.0, {}, {});
  const int first_copy = nodes + arcs;
  if (via_copy)
    for (int e = 0; e < arcs; ++e) m.addRow(0.0, 0.0, {}, {});
  for (int e = 0; e < arcs; ++e) {
    const double u = cap(rng);
    const int rows[3] = {arc[e].first, arc[e].second, via_copy ? first_copy + e : first_vub + e};
    const double vals[3] = {-1.0, 1.0, 1.0};
    m.addColumn(var(rng), 0.0, u, rows, vals);  // x_e
  }
  for (int e = 0; e < arcs; ++e) {
    const int rows[1] = {first_vub + e};
    const double u = m.col_upper[e];
    const double vals[1] = {-u};
    m.addColumn(fixed(rng), 0.0, 1.0, rows, vals, {}, true);  // y_e
  }
  for (int e = 0; e < arcs && via_copy; ++e) {
    const int rows[2] = {first_vub + e, first_copy + e};
    const double vals[2] = {1.0, -1.0};
    m.addColumn(0.0, 0.0, m.col_upper[e], rows, vals);  // w_e
  }
  return m;
}

std::vector<SparseRow> rowsOf(const LpModel& m) {
  std::vector<SparseRow> rows(static_cast<std::size_t>(m.numRows()));
  for (int j = 0; j < m.numCols(); ++j)
    for (int e = m.a.start[j]; e < m.a.start[j + 1]; ++e) {
      rows[m.a.index[e]].cols.push_back(j);
      rows[m.a.index[e]].vals.push_back(m.a.value[e]);
    }
  return rows;
}

/// Smallest value of the cut's left-hand side over the mixed-integer points
/// (+inf when there is none), minus its rhs.
double worstSlack(const LpModel& m, const Cut& cut) {
  std::vector<int> ints;
  for (int j = 0; j < m.numCols(); ++j)
    if (m.is_integer[j]) ints.push_back(j);
  double worst = kInf;
  const int k = static_cast<int>(ints.size());
  for (long mask = 0; mask < (1L << k); ++mask) {
    LpModel lp = m;
    lp.is_integer.assign(static_cast<std::size_t>(m.numCols()), 0);
    std::fill(lp.cost.begin(), lp.cost.end(), 0.0);
    for (std::size_t e = 0; e < cut.cols.size(); ++e) lp.cost[cut.cols[e]] += cut.vals[e];
    for (int t = 0; t < k; ++t) lp.col_lower[ints[t]] = lp.col_upper[ints[t]] = (mask >> t) & 1;
    DualSimplex s;
    s.load(lp);
    const LpResult r = s.solve();
    if (r.status == LpStatus::kInfeasible) continue;
    REQUIRE(r.status == LpStatus::kOptimal);
    worst = std::min(worst, r.objective - cut.rhs);
  }
  return worst;
}

struct CutCounts {
  int single = 0, aggregated = 0, violated = 0;
  int narrow = 0;  ///< aggregated cuts at the same points with max_fraction 0.95
};

/// Separates single-row and aggregated c-MIR cuts at the LP optimum of m, adds
/// them as rows and repeats (`rounds` LP points in all); every cut must be
/// violated by its LP point and valid for every mixed-integer point of
/// `original` (m itself when null). `lb` / `ub`: the column bounds the
/// separators use (m's when null), e.g. the implied bounds of presolve.
void checkCutRounds(const LpModel& m, int arcs, int rounds, CutCounts& n, const LpModel* original = nullptr,
                    const std::vector<double>* lb = nullptr, const std::vector<double>* ub = nullptr) {
  const LpModel& ref = original ? *original : m;
  const std::vector<double>& col_lower = lb ? *lb : m.col_lower;
  const std::vector<double>& col_upper = ub ? *ub : m.col_upper;
  const std::vector<SparseRow> rows = rowsOf(m);
  std::vector<mip::VariableBound> vlb, vub;
  mip::detectVariableBounds(rows, m.row_lower, m.row_upper, col_lower, col_upper, m.is_integer, vlb, vub);
  // every flow column has its x_e <= U_e y_e bound (presolve may tighten,
  // remove or fix them)
  for (int e = 0; e < arcs && !original; ++e) {
    REQUIRE(vub[e].col == arcs + e);
    REQUIRE(vub[e].coef == Approx(m.col_upper[e]));
  }
  LpModel lp = m;
  for (int round = 0; round < rounds; ++round) {
    DualSimplex s;
    s.load(lp);
    const LpResult r = s.solve();
    if (r.status != LpStatus::kOptimal) return;
    const std::vector<double>& x = r.solution.x;
    std::vector<Cut> cuts;
    for (int i = 0; i < m.numRows(); ++i) {
      auto c = mip::mixedIntegerRounding(rows[i], m.row_lower[i], m.row_upper[i], x, col_lower, col_upper,
                                         m.is_integer, 1e-6);
      if (c) {
        cuts.push_back(*c);
        ++n.single;
      }
    }
    mip::AggregationContext ctx;
    ctx.rows = rows;
    ctx.lower = m.row_lower;
    ctx.upper = m.row_upper;
    ctx.col_start = m.a.start;
    ctx.col_index = m.a.index;
    ctx.col_value = m.a.value;
    ctx.x = x;
    ctx.col_lower = col_lower;
    ctx.col_upper = col_upper;
    ctx.is_integer = m.is_integer;
    ctx.vlb = vlb;
    ctx.vub = vub;
    for (Cut& c : mip::aggregatedMir(ctx)) {
      cuts.push_back(c);
      ++n.aggregated;
    }
    ctx.max_fraction = 0.95;
    n.narrow += static_cast<int>(mip::aggregatedMir(ctx).size());
    for (const Cut& c : cuts) {
      // the LP point violates it ...
      if (mip::cutViolation(c, x) > 1e-7) ++n.violated;
      // ... and no mixed-integer point does
      INFO("round " << round << ", cut with " << c.cols.size() << " terms, rhs " << c.rhs);
      REQUIRE(worstSlack(ref, c) >= -1e-6 * std::max(1.0, std::abs(c.rhs)));
      lp.addRow(c.rhs, kInf, c.cols, c.vals);
    }
    if (cuts.empty()) return;
  }
}

}  // namespace

TEST_CASE("c-MIR: single-row and aggregated cuts are valid on random fixed-charge flows") {
  std::mt19937 rng(20261214);
  CutCounts n;
  for (int inst = 0; inst < 40; ++inst) {
    const int nodes = 3 + inst % 3, arcs = 5 + inst % 3;
    checkCutRounds(fixedCharge(rng, nodes, arcs), arcs, 3, n);
  }
  INFO("single-row cuts " << n.single << ", aggregated cuts " << n.aggregated);
  CAPTURE(n.single, n.aggregated);
  CHECK(n.aggregated > 0);
  CHECK(n.violated == n.single + n.aggregated);
}

TEST_CASE("c-MIR: cuts are valid when capacities are large against the demands (f close to 1)") {
  // capacities 40..100 against demands 1..6: frac(beta / U) is about 1 - d / U
  std::mt19937 rng(20261215);
  CutCounts n;
  for (int inst = 0; inst < 30; ++inst) {
    const int nodes = 3 + inst % 3, arcs = 5 + inst % 3;
    checkCutRounds(fixedCharge(rng, nodes, arcs, 40, 100), arcs, 3, n);
  }
  INFO("single-row cuts " << n.single << ", aggregated cuts " << n.aggregated << ", with f <= 0.95 only "
                          << n.narrow);
  CAPTURE(n.single, n.aggregated, n.narrow);
  // the cuts with f in (0.95, 0.999] are among those checked
  CHECK(n.aggregated > n.narrow);
  CHECK(n.violated == n.single + n.aggregated);
}

TEST_CASE("c-MIR: cuts from the presolved model with its implied bounds are valid for the original model") {
  // as in the solver: rows after presolve's coefficient tightening, bound
  // substitution with the implied bounds of the continuous columns
  std::mt19937 rng(20261216);
  CutCounts n;
  int implied = 0;
  for (int inst = 0; inst < 30; ++inst) {
    const int nodes = 3 + inst % 3, arcs = 5 + inst % 3;
    const LpModel m = fixedCharge(rng, nodes, arcs, 20, 60);
    LpModel pre = m;
    std::vector<double> lb, ub;
    const mip::PresolveStats st = mip::presolveMip(pre, 1e-9, &lb, &ub);
    if (st.infeasible) continue;
    for (int j = 0; j < m.numCols(); ++j)
      if (!m.is_integer[j] && ub[j] < m.col_upper[j]) ++implied;
    checkCutRounds(pre, arcs, 3, n, &m, &lb, &ub);
  }
  INFO("single-row cuts " << n.single << ", aggregated cuts " << n.aggregated << ", implied bounds "
                          << implied);
  CAPTURE(n.single, n.aggregated, implied);
  CHECK(implied > 0);
  CHECK(n.aggregated > 0);
  CHECK(n.violated == n.single + n.aggregated);
}

namespace {

/// Whether some mixed-integer point of m has integer column col at value v.
bool hasPointWith(const LpModel& m, int col, double v) {
  std::vector<int> ints;
  for (int j = 0; j < m.numCols(); ++j)
    if (m.is_integer[j]) ints.push_back(j);
  const int k = static_cast<int>(ints.size());
  for (long mask = 0; mask < (1L << k); ++mask) {
    LpModel lp = m;
    lp.is_integer.assign(static_cast<std::size_t>(m.numCols()), 0);
    bool skip = false;
    for (int t = 0; t < k; ++t) {
      const double b = static_cast<double>((mask >> t) & 1);
      if (ints[t] == col && b != v) skip = true;
      lp.col_lower[ints[t]] = lp.col_upper[ints[t]] = b;
    }
    if (skip) continue;
    DualSimplex s;
    s.load(lp);
    const LpResult r = s.solve();
    if (r.status != LpStatus::kInfeasible) return true;
  }
  return false;
}

}  // namespace

TEST_CASE("probing: fixings, implied bound cuts and the variable bounds they give c-MIR are valid") {
  // random fixed-charge flows, half with the bound row on a copy of the flow
  // (x_e's variable bound only probing finds), some with a row x_0 >= 1 (y_0
  // = 0 infeasible: a fixing) and some with a budget row over the y
  std::mt19937 rng(20261218);
  int implied = 0, fixings = 0, vubs = 0, cuts = 0, violated = 0;
  for (int inst = 0; inst < 40; ++inst) {
    const int nodes = 3 + inst % 3, arcs = 5 + inst % 3;
    const bool via_copy = inst % 2 == 1;
    LpModel m = fixedCharge(rng, nodes, arcs, 3, 12, via_copy);
    if (inst % 4 >= 2) {
      const int c[1] = {0};
      const double v[1] = {1.0};
      m.addRow(1.0, kInf, c, v);
    }
    if (inst % 3 == 0) {
      std::vector<int> c;
      std::vector<double> v;
      for (int e = 0; e < arcs; ++e) {
        c.push_back(arcs + e);
        v.push_back(1.0);
      }
      m.addRow(-kInf, arcs - 2, c, v);
    }
    const mip::ProbingResult pr =
        mip::probeBinaries(m, m.col_lower, m.col_upper, m.is_integer, {}, duet::Termination{});
    if (pr.infeasible) {
      for (int j = 0; j < m.numCols(); ++j)
        if (m.is_integer[j]) REQUIRE_FALSE(hasPointWith(m, j, 0.0));
      continue;
    }
    for (int j : pr.fixed_to_zero) REQUIRE_FALSE(hasPointWith(m, j, 1.0));
    for (int j : pr.fixed_to_one) REQUIRE_FALSE(hasPointWith(m, j, 0.0));
    fixings += static_cast<int>(pr.fixed_to_zero.size() + pr.fixed_to_one.size());
    LpModel fixed = m;
    for (int j : pr.fixed_to_zero) fixed.col_lower[j] = fixed.col_upper[j] = 0.0;
    for (int j : pr.fixed_to_one) fixed.col_lower[j] = fixed.col_upper[j] = 1.0;
    for (const mip::ImpliedBound& ib : pr.implied) {
      const Cut c = mip::impliedBoundCut(ib);
      INFO("implied bound of column " << ib.col << " by " << ib.bin << ": " << ib.b0 << ", " << ib.b1);
      REQUIRE(worstSlack(m, c) >= -1e-6 * std::max(1.0, std::abs(c.rhs)));
      ++implied;
    }
    // aggregated c-MIR with the variable bounds of the rows and of probing
    const std::vector<SparseRow> rows = rowsOf(fixed);
    std::vector<mip::VariableBound> vlb, vub;
    mip::detectVariableBounds(rows, fixed.row_lower, fixed.row_upper, fixed.col_lower, fixed.col_upper,
                              fixed.is_integer, vlb, vub);
    const auto before = std::count_if(vub.begin(), vub.end(), [](const auto& b) { return b.col >= 0; });
    mip::addImpliedVariableBounds(pr.implied, fixed.is_integer, vlb, vub);
    vubs += static_cast<int>(std::count_if(vub.begin(), vub.end(), [](const auto& b) { return b.col >= 0; }) -
                             before);
    LpModel lp = fixed;
    for (int round = 0; round < 3; ++round) {
      DualSimplex s;
      s.load(lp);
      const LpResult r = s.solve();
      if (r.status != LpStatus::kOptimal) break;
      mip::AggregationContext ctx;
      ctx.rows = rows;
      ctx.lower = fixed.row_lower;
      ctx.upper = fixed.row_upper;
      ctx.col_start = fixed.a.start;
      ctx.col_index = fixed.a.index;
      ctx.col_value = fixed.a.value;
      ctx.x = r.solution.x;
      ctx.col_lower = fixed.col_lower;
      ctx.col_upper = fixed.col_upper;
      ctx.is_integer = fixed.is_integer;
      ctx.vlb = vlb;
      ctx.vub = vub;
      std::vector<Cut> round_cuts = mip::aggregatedMir(ctx);
      for (const mip::ImpliedBound& ib : pr.implied) {
        const Cut c = mip::impliedBoundCut(ib);
        if (mip::cutViolation(c, r.solution.x) > 1e-6) round_cuts.push_back(c);
      }
      if (round_cuts.empty()) break;
      for (const Cut& c : round_cuts) {
        if (mip::cutViolation(c, r.solution.x) > 1e-7) ++violated;
        REQUIRE(worstSlack(m, c) >= -1e-6 * std::max(1.0, std::abs(c.rhs)));
        lp.addRow(c.rhs, kInf, c.cols, c.vals);
        ++cuts;
      }
    }
  }
  CAPTURE(implied, fixings, vubs, cuts, violated);
  CHECK(implied > 0);
  CHECK(fixings > 0);
  CHECK(vubs > 0);
  CHECK(cuts > 0);
  CHECK(violated == cuts);
}
