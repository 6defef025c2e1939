// The MIP presolve keeps the mixed-integer points: on small random models with
// binaries, continuous columns, variable upper bounds x <= U y with a large U,
// capacity rows (which imply continuous bounds below U, so that implied-bound
// and coefficient tightening both act) and demand rows, every binary
// assignment gives the same LP optimum over the continuous columns in the
// original and the presolved model (or is infeasible in both), for several
// objectives. Assignments that the presolved integer bounds exclude must be
// infeasible in the original.
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <catch2/catch.hpp>

#include "duet/milp/dual_simplex.h"
#include "duet/milp/lp_model.h"
#include "mip/presolve.h"

namespace {

using namespace duet::milp;

struct Instance {
  LpModel model;
  std::vector<int> binaries;
};

Instance randomModel(std::mt19937& rng, int nc, int nb) {
  std::uniform_int_distribution<int> big(20, 100), cap(8, 40), dem(1, 5), coef(1, 3), pick(0, 2);
  std::uniform_real_distribution<double> cost(-3.0, 6.0);
  Instance in;
  LpModel& m = in.model;
  // columns first (no entries), rows appended with addRow
  for (int j = 0; j < nc; ++j) {
    m.addColumn(cost(rng), 0.0, pick(rng) == 0 ? kInf : 200.0, {}, {});
  }
  for (int k = 0; k < nb; ++k) {
    in.binaries.push_back(nc + k);
    m.addColumn(cost(rng) + 4.0, 0.0, 1.0, {}, {}, {}, true);
  }
  // variable upper bounds x_j <= U y_k
  for (int j = 0; j < nc; ++j) {
    const int k = nc + j % nb;
    const int cols[2] = {j, k};
    const double vals[2] = {1.0, -static_cast<double>(big(rng))};
    m.addRow(-kInf, 0.0, cols, vals);
  }
  // capacity rows over two or three continuous columns (and maybe a binary)
  for (int t = 0; t < 2; ++t) {
    std::vector<int> cols;
    std::vector<double> vals;
    for (int j = 0; j < nc; ++j)
      if (pick(rng) != 0) {
        cols.push_back(j);
        vals.push_back(coef(rng));
      }
    if (cols.empty()) continue;
    if (pick(rng) == 0) {
      cols.push_back(nc + t % nb);
      vals.push_back(coef(rng));
    }
    m.addRow(-kInf, cap(rng), cols, vals);
  }
  // demand rows: some continuous columns must carry flow
  for (int t = 0; t < 2; ++t) {
    std::vector<int> cols;
    std::vector<double> vals;
    for (int j = 0; j < nc; ++j)
      if (pick(rng) == 0 || j == t) {
        cols.push_back(j);
        vals.push_back(1.0);
      }
    m.addRow(dem(rng), kInf, cols, vals);
  }
  // a knapsack row over the binaries
  {
    std::vector<int> cols;
    std::vector<double> vals;
    for (int k = 0; k < nb; ++k) {
      cols.push_back(nc + k);
      vals.push_back(coef(rng));
    }
    m.addRow(-kInf, 2.0 + nb, cols, vals);
  }
  return in;
}

/// LP optimum over the continuous columns with the binaries fixed to `mask`
/// (+inf when infeasible).
double fixedValue(const LpModel& m, const std::vector<int>& bin, long mask) {
  LpModel lp = m;
  lp.is_integer.assign(static_cast<std::size_t>(m.numCols()), 0);
  for (std::size_t t = 0; t < bin.size(); ++t) lp.col_lower[bin[t]] = lp.col_upper[bin[t]] = (mask >> t) & 1;
  DualSimplex s;
  s.load(lp);
  const LpResult r = s.solve();
  if (r.status == LpStatus::kInfeasible) return kInf;
  REQUIRE(r.status == LpStatus::kOptimal);
  return r.objective;
}

}  // namespace

TEST_CASE("MIP presolve: implied continuous bounds and coefficient tightening keep every mixed-integer point") {
  std::mt19937 rng(20261215);
  std::uniform_real_distribution<double> cost(-3.0, 6.0);
  int tightened_bounds = 0 /* continuous upper bounds */, tightened_coefficients = 0, compared = 0, infeasible_models = 0;
  for (int inst = 0; inst < 60; ++inst) {
    Instance in = randomModel(rng, 3 + inst % 4, 2 + inst % 4);
    for (int obj = 0; obj < 3; ++obj) {
      if (obj > 0)
        for (double& c : in.model.cost) c = cost(rng);
      LpModel pre = in.model;
      const mip::PresolveStats st = mip::presolveMip(pre, 1e-9);
      for (int j = 0; j < pre.numCols(); ++j)
        if (!pre.is_integer[j] && pre.col_upper[j] < in.model.col_upper[j]) ++tightened_bounds;
      tightened_coefficients += st.tightened_coefficients;
      const long count = 1L << in.binaries.size();
      for (long mask = 0; mask < count; ++mask) {
        const double orig = fixedValue(in.model, in.binaries, mask);
        bool excluded = st.infeasible;
        for (std::size_t t = 0; t < in.binaries.size() && !excluded; ++t) {
          const double v = static_cast<double>((mask >> t) & 1);
          excluded = v < pre.col_lower[in.binaries[t]] || v > pre.col_upper[in.binaries[t]];
        }
        INFO("instance " << inst << ", objective " << obj << ", assignment " << mask);
        if (excluded) {
          REQUIRE(orig == kInf);
          continue;
        }
        const double now = fixedValue(pre, in.binaries, mask);
        if (orig == kInf) {
          REQUIRE(now == kInf);
        } else {
          REQUIRE(now != kInf);
          REQUIRE(now == Approx(orig).epsilon(1e-7).margin(1e-7));
        }
        ++compared;
      }
      if (st.infeasible) ++infeasible_models;
    }
  }
  CAPTURE(tightened_bounds, tightened_coefficients, compared, infeasible_models);
  // the reductions under test did act
  CHECK(tightened_bounds > 0);
  CHECK(tightened_coefficients > 0);
  CHECK(compared > 1000);
}
