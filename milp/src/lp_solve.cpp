#include "duet/milp/lp_solve.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace duet::milp {
namespace {

// A point counts as at a bound when within this relative distance of it
// (|v - bound| <= kActiveBoundTol * (1 + |bound|)) in the KKT check of a postsolved point.
constexpr double kActiveBoundTol = 1e-7;
// A postsolved point the cleanup solve did not confirm is still accepted when its
// relative KKT errors are below this multiple of the simplex's feasibility tolerances.
constexpr double kKktAcceptFactor = 10.0;

// The result of a solve that the Termination stopped before or between steps
// (no solution).
LpResult stoppedResult(StopReason why) {
  LpResult r;
  r.status = why == StopReason::kInterrupted ? LpStatus::kInterrupted : LpStatus::kTimeLimit;
  return r;
}

// Statuses that end solveLp as they are: limits and interrupts are answers, not
// failures for which the original model is solved again.
bool isStop(LpStatus s) {
  return s == LpStatus::kTimeLimit || s == LpStatus::kIterationLimit || s == LpStatus::kInterrupted;
}

// Largest violations of primal feasibility and of the dual sign conditions
// (complementary slackness with the basis statuses relaxed to "any active
// bound") of a point of `m`, relative to 1 + |bound| and 1 + |c_j|.
struct Kkt {
  double primal = 0.0;
  double dual = 0.0;
};

Kkt kktErrors(const LpModel& m, const LpSolution& s) {
  Kkt k;
  const double sg = m.sense == ObjSense::kMaximize ? -1.0 : 1.0;
  const auto act = m.rowActivity(s.x);
  auto viol = [](double v, double lo, double up) {
    return std::max({0.0, (lo - v) / (1.0 + std::fabs(lo)), (v - up) / (1.0 + std::fabs(up))});
  };
  // A multiplier mult (minimisation sense) may be > 0 only at the lower bound
  // and < 0 only at the upper bound of its variable.
  auto dualViol = [](double mult, double v, double lo, double up, double scale) {
    const bool at_lo = std::isfinite(lo) && std::fabs(v - lo) <= kActiveBoundTol * (1.0 + std::fabs(lo));
    const bool at_up = std::isfinite(up) && std::fabs(v - up) <= kActiveBoundTol * (1.0 + std::fabs(up));
    double e = 0.0;
    if (mult > 0 && !at_lo) e = mult;
    if (mult < 0 && !at_up) e = -mult;
    return e / scale;
  };
  for (int j = 0; j < m.numCols(); ++j) {
    k.primal = std::max(k.primal, viol(s.x[j], m.col_lower[j], m.col_upper[j]));
    double d = m.cost[j];
    for (int p = m.a.start[j]; p < m.a.start[j + 1]; ++p) d -= m.a.value[p] * s.row_dual[m.a.index[p]];
    k.dual = std::max(k.dual, dualViol(sg * d, s.x[j], m.col_lower[j], m.col_upper[j], 1.0 + std::fabs(m.cost[j])));
  }
  for (int i = 0; i < m.numRows(); ++i) {
    k.primal = std::max(k.primal, viol(act[i], m.row_lower[i], m.row_upper[i]));
    k.dual = std::max(k.dual, dualViol(sg * s.row_dual[i], act[i], m.row_lower[i], m.row_upper[i], 1.0));
  }
  return k;
}

}  // namespace

LpSolveResult solveLp(const LpModel& model, const LpSolveOptions& options) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - t0).count(); };
  model.validate();
  LpSolveResult out;
  DualSimplex::Options sopt = options.simplex;
  // Every DualSimplex below gets the caller's Termination (in sopt); it is also
  // checked before each step, so that a stop needs no scaling or factorisation.
  const duet::Termination& term = options.simplex.termination;

  auto solveOriginal = [&](const Basis* start) {
    if (const StopReason why = term.reason(); why != StopReason::kNone) return stoppedResult(why);
    DualSimplex ds(sopt);
    ds.options().time_limit_s = std::max(0.0, options.simplex.time_limit_s - elapsed());
    if (options.simplex.iteration_limit != INT64_MAX)
      ds.options().iteration_limit = std::max<std::int64_t>(0, options.simplex.iteration_limit - out.reduced_iterations);
    ds.load(model);
    if (start) ds.setBasis(*start);
    return ds.solve();
  };
  auto finish = [&](LpResult r, std::int64_t extra) {
    out.lp = std::move(r);
    out.lp.iterations += extra;
    out.lp.time_s = elapsed();
    return out;
  };

  if (!options.presolve) return finish(solveOriginal(nullptr), 0);
  if (const StopReason why = term.reason(); why != StopReason::kNone) return finish(stoppedResult(why), 0);

  Presolve pre(options.presolve_options);
  out.presolve_status = pre.run(model);
  out.presolve = pre.stats();
  if (const StopReason why = term.reason(); why != StopReason::kNone) return finish(stoppedResult(why), 0);
  if (out.presolve_status != PresolveStatus::kReduced) return finish(solveOriginal(nullptr), 0);

  const LpModel& red = pre.reduced();
  LpSolution red_solution;
  if (red.numCols() > 0 || red.numRows() > 0) {
    DualSimplex ds(sopt);
    ds.load(red);
    LpResult r = ds.solve();
    out.reduced_iterations = r.iterations;
    if (r.status != LpStatus::kOptimal) {
      if (isStop(r.status)) {
        r.solution = {};
        return finish(std::move(r), 0);
      }
      return finish(solveOriginal(nullptr), out.reduced_iterations);
    }
    red_solution = std::move(r.solution);
  }
  LpSolution full = pre.postsolve(red_solution);
  if (const StopReason why = term.reason(); why != StopReason::kNone)
    return finish(stoppedResult(why), out.reduced_iterations);
  LpResult clean = solveOriginal(&full.basis);
  out.cleanup_iterations = clean.iterations;
  out.presolved = true;
  if (clean.status == LpStatus::kOptimal || isStop(clean.status))
    return finish(std::move(clean), out.reduced_iterations);
  // The cleanup did not confirm the postsolved basis. Keep the postsolved
  // point when it satisfies the optimality conditions, else solve from scratch.
  const Kkt kkt = kktErrors(model, full);
  if (kkt.primal <= kKktAcceptFactor * sopt.primal_feasibility_tol &&
      kkt.dual <= kKktAcceptFactor * sopt.dual_feasibility_tol) {
    LpResult r;
    r.status = LpStatus::kOptimal;
    r.objective = model.objectiveValue(full.x);
    r.max_primal_infeasibility = kkt.primal;
    r.max_dual_infeasibility = kkt.dual;
    r.solution = std::move(full);
    return finish(std::move(r), out.reduced_iterations + out.cleanup_iterations);
  }
  out.presolved = false;
  return finish(solveOriginal(nullptr), out.reduced_iterations + out.cleanup_iterations);
}

}  // namespace duet::milp
