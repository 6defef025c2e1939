// Stage 2 of the smoother (planners/smoothing.h): the time-scaling NLP on Ipopt. The only
// translation unit of duet that includes Ipopt's headers.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>

#include "smoothing_model.h"

namespace duet::planners::detail {
namespace {

using Ipopt::Index;
using Ipopt::Number;
constexpr double kInf = 2e19;  // Ipopt's default "infinite" bound

// One separation family: interval n (knots n and n + 1), the pieces p0, p1 it lies in.
struct Separation {
  int n = 0;
  int p0 = 0;
  int p1 = 0;
};

class ScheduleNlp : public Ipopt::TNLP {
 public:
  ScheduleNlp(const Timelines& tl, const NearPairs& near, const SchedulePath& start, const RefineSettings& s,
              const duet::Termination& term)
      : tl_(tl), start_(start), s_(s), term_(term) {
    knots_ = static_cast<int>(start.size());
    const int intervals = knots_ - 1;
    piece_.assign(static_cast<std::size_t>(intervals), {-1, -1});
    for (int n = 0; n < intervals; ++n) {
      for (int k = 0; k < core::kNumArms; ++k) {
        const auto ku = static_cast<std::size_t>(k);
        piece_[static_cast<std::size_t>(n)][ku] = tl.arm[ku].pieceFor(
            start[static_cast<std::size_t>(n)].tau[ku], start[static_cast<std::size_t>(n) + 1].tau[ku]);
      }
    }
    lo_.assign(static_cast<std::size_t>(2 * knots_), 0.0);
    hi_.assign(static_cast<std::size_t>(2 * knots_), 0.0);
    for (int n = 0; n < knots_; ++n) {
      for (int k = 0; k < core::kNumArms; ++k) {
        const auto ku = static_cast<std::size_t>(k);
        double lo = -kInf, hi = kInf;
        for (int m : {n - 1, n}) {
          if (m < 0 || m >= intervals) continue;
          const int p = piece_[static_cast<std::size_t>(m)][ku];
          if (p < 0) {
            lo = std::max(lo, 0.0), hi = std::min(hi, 0.0);
            continue;
          }
          lo = std::max(lo, tl.arm[ku].pieces[static_cast<std::size_t>(p)].t0);
          hi = std::min(hi, tl.arm[ku].pieces[static_cast<std::size_t>(p)].t1);
        }
        if (n == 0) lo = hi = 0.0;
        if (n == knots_ - 1) lo = hi = tl.arm[ku].total;
        const double v = start[static_cast<std::size_t>(n)].tau[ku];
        if (lo > v) lo = v;  // never make the start infeasible through rounding
        if (hi < v) hi = v;
        lo_[static_cast<std::size_t>(2 * n + k)] = lo;
        hi_[static_cast<std::size_t>(2 * n + k)] = hi;
      }
    }
    for (int n = 0; n < intervals; ++n) {
      const auto& p = piece_[static_cast<std::size_t>(n)];
      if (!near.at(p[0], p[1])) continue;
      if (s.picker) {
        sep_.push_back({n, p[0], p[1]});
      } else {
        // No smooth distance for the Kuka arms: keep the knots of a near interval fixed.
        for (int m : {n, n + 1}) {
          for (int k = 0; k < core::kNumArms; ++k) {
            const auto i = static_cast<std::size_t>(2 * m + k);
            lo_[i] = hi_[i] = start[static_cast<std::size_t>(m)].tau[static_cast<std::size_t>(k)];
          }
        }
      }
    }
  }

  SchedulePath result;
  int iterations = 0;

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    const int intervals = knots_ - 1;
    n = 2 * knots_ + intervals + static_cast<Index>(sep_.size());
    m = 4 * intervals + 2 * static_cast<Index>(sep_.size());
    // Per interval and arm: (tau_n+1 - tau_n) 2 entries, (dt - tau_n+1 + tau_n) 3 entries.
    // Per separation end: theta, tau_0, tau_1.
    nnz_jac_g = 10 * intervals + 6 * static_cast<Index>(sep_.size());
    nnz_h_lag = 0;
    index_style = TNLP::C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l, Number* g_u) override {
    for (Index i = 0; i < n; ++i) x_l[i] = -kInf, x_u[i] = kInf;
    for (int i = 0; i < 2 * knots_; ++i)
      x_l[i] = lo_[static_cast<std::size_t>(i)], x_u[i] = hi_[static_cast<std::size_t>(i)];
    for (int i = 0; i < knots_ - 1; ++i) x_l[dtIndex(i)] = 0.0;
    for (Index i = 0; i < m; ++i) g_l[i] = 0.0, g_u[i] = kInf;
    return true;
  }

  bool get_starting_point(Index, bool, Number* x, bool, Number*, Number*, Index, bool, Number*) override {
    for (int n = 0; n < knots_; ++n) {
      for (int k = 0; k < core::kNumArms; ++k)
        x[2 * n + k] = start_[static_cast<std::size_t>(n)].tau[static_cast<std::size_t>(k)];
    }
    for (int n = 0; n + 1 < knots_; ++n) {
      x[dtIndex(n)] = start_[static_cast<std::size_t>(n) + 1].t - start_[static_cast<std::size_t>(n)].t;
    }
    for (std::size_t j = 0; j < sep_.size(); ++j) {
      // The closest point c of the relative segment to the origin: the line through c
      // normal to it separates the segment from the disc of radius |c|.
      const Separation& sp = sep_[j];
      const auto d0 = rel(sp, x, sp.n), d1 = rel(sp, x, sp.n + 1);
      const double wx = d1[0] - d0[0], wy = d1[1] - d0[1], ww = wx * wx + wy * wy;
      const double u = ww > 0.0 ? std::clamp(-(d0[0] * wx + d0[1] * wy) / ww, 0.0, 1.0) : 0.0;
      x[thetaIndex(j)] = std::atan2(d0[1] + u * wy, d0[0] + u * wx);
    }
    return true;
  }

  bool eval_f(Index, const Number* x, bool, Number& obj) override {
    obj = 0.0;
    for (int n = 0; n + 1 < knots_; ++n) obj += x[dtIndex(n)];
    return true;
  }
  bool eval_grad_f(Index n, const Number*, bool, Number* g) override {
    for (Index i = 0; i < n; ++i) g[i] = 0.0;
    for (int i = 0; i + 1 < knots_; ++i) g[dtIndex(i)] = 1.0;
    return true;
  }

  bool eval_g(Index, const Number* x, bool, Index, Number* g) override {
    Index r = 0;
    for (int n = 0; n + 1 < knots_; ++n) {
      for (int k = 0; k < core::kNumArms; ++k) {
        const double d = x[2 * (n + 1) + k] - x[2 * n + k];
        g[r++] = d;
        g[r++] = x[dtIndex(n)] - d;
      }
    }
    for (std::size_t j = 0; j < sep_.size(); ++j) {
      const Separation& sp = sep_[j];
      const double th = x[thetaIndex(j)];
      for (int m : {sp.n, sp.n + 1}) {
        const auto d = rel(sp, x, m);
        g[r++] = std::cos(th) * d[0] + std::sin(th) * d[1] - s_.separation;
      }
    }
    return true;
  }

  bool eval_jac_g(Index, const Number* x, bool, Index, Index, Index* iRow, Index* jCol,
                  Number* values) override {
    Index e = 0, r = 0;
    auto put = [&](Index row, Index col, double v) {
      if (values) {
        values[e] = v;
      } else {
        iRow[e] = row;
        jCol[e] = col;
      }
      ++e;
    };
    for (int n = 0; n + 1 < knots_; ++n) {
      for (int k = 0; k < core::kNumArms; ++k) {
        put(r, 2 * (n + 1) + k, 1.0);
        put(r, 2 * n + k, -1.0);
        ++r;
        put(r, dtIndex(n), 1.0);
        put(r, 2 * (n + 1) + k, -1.0);
        put(r, 2 * n + k, 1.0);
        ++r;
      }
    }
    for (std::size_t j = 0; j < sep_.size(); ++j) {
      const Separation& sp = sep_[j];
      const double th = values ? x[thetaIndex(j)] : 0.0;
      const double c = std::cos(th), s = std::sin(th);
      const auto g0 = slope(0, sp.p0), g1 = slope(1, sp.p1);
      for (int m : {sp.n, sp.n + 1}) {
        const auto d = values ? rel(sp, x, m) : std::array<double, 2>{0.0, 0.0};
        put(r, thetaIndex(j), -s * d[0] + c * d[1]);
        put(r, 2 * m, c * g0[0] + s * g0[1]);
        put(r, 2 * m + 1, -(c * g1[0] + s * g1[1]));
        ++r;
      }
    }
    return true;
  }

  bool intermediate_callback(Ipopt::AlgorithmMode, Index iter, Number, Number, Number, Number, Number, Number,
                             Number, Number, Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    iterations = iter;
    return !term_.stop();
  }

  void finalize_solution(Ipopt::SolverReturn, Index, const Number* x, const Number*, const Number*, Index,
                         const Number*, const Number*, Number, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    // Clean up: tau within its bounds and monotone, each interval as short as the limits
    // allow (max of the two tau steps), empty intervals dropped.
    result.clear();
    std::array<double, core::kNumArms> prev{0.0, 0.0};
    double t = 0.0;
    for (int n = 0; n < knots_; ++n) {
      Knot kn;
      double step = 0.0;
      for (int k = 0; k < core::kNumArms; ++k) {
        const auto i = static_cast<std::size_t>(2 * n + k);
        double v = std::clamp(x[2 * n + k], lo_[i], hi_[i]);
        if (n > 0) v = std::max(v, prev[static_cast<std::size_t>(k)]);
        step = std::max(step, v - prev[static_cast<std::size_t>(k)]);
        kn.tau[static_cast<std::size_t>(k)] = v;
      }
      if (n > 0 && step <= 0.0 && n + 1 < knots_) continue;
      t += step;
      kn.t = n == 0 ? 0.0 : t;
      prev = kn.tau;
      result.push_back(kn);
    }
  }

 private:
  Index dtIndex(int n) const { return 2 * knots_ + n; }
  Index thetaIndex(std::size_t j) const { return 2 * knots_ + (knots_ - 1) + static_cast<Index>(j); }
  // d(tau) / d tau of arm k's disc centre on piece p.
  std::array<double, 2> slope(int k, int p) const {
    const Piece& pc = tl_.arm[static_cast<std::size_t>(k)].pieces[static_cast<std::size_t>(p)];
    const double L = pc.t1 - pc.t0;
    return {(pc.b[0] - pc.a[0]) / L, (pc.b[1] - pc.a[1]) / L};
  }
  // p_0(tau_0,m) - p_1(tau_1,m) on the separation's pieces (linear in tau).
  std::array<double, 2> rel(const Separation& sp, const Number* x, int m) const {
    const Piece& a = tl_.arm[0].pieces[static_cast<std::size_t>(sp.p0)];
    const Piece& b = tl_.arm[1].pieces[static_cast<std::size_t>(sp.p1)];
    const auto ga = slope(0, sp.p0), gb = slope(1, sp.p1);
    const double ua = x[2 * m] - a.t0, ub = x[2 * m + 1] - b.t0;
    return {a.a[0] + ua * ga[0] - (b.a[0] + ub * gb[0]), a.a[1] + ua * ga[1] - (b.a[1] + ub * gb[1])};
  }

  const Timelines& tl_;
  const SchedulePath& start_;
  const RefineSettings& s_;
  const duet::Termination& term_;
  int knots_ = 0;
  std::vector<std::array<int, core::kNumArms>> piece_;
  std::vector<double> lo_, hi_;
  std::vector<Separation> sep_;
};

const char* statusText(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded:
      return "solved";
    case Ipopt::Solved_To_Acceptable_Level:
      return "solved to acceptable level";
    case Ipopt::Infeasible_Problem_Detected:
      return "infeasible";
    case Ipopt::Maximum_Iterations_Exceeded:
      return "iteration limit";
    case Ipopt::Maximum_CpuTime_Exceeded:
      return "time limit";
    case Ipopt::User_Requested_Stop:
      return "stopped";
    case Ipopt::Restoration_Failed:
      return "restoration failed";
    default:
      return "failed";
  }
}

}  // namespace

RefineOutcome refineSchedule(const Timelines& timelines, const NearPairs& near, const SchedulePath& start,
                             const RefineSettings& settings, const duet::Termination& term) {
  RefineOutcome out;
  if (start.size() < 2) {
    out.status = "nothing to refine";
    return out;
  }
  Ipopt::SmartPtr<ScheduleNlp> nlp = new ScheduleNlp(timelines, near, start, settings, term);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetStringValue("hessian_approximation", "limited-memory");
  app->Options()->SetIntegerValue("max_iter", settings.max_iterations);
  app->Options()->SetNumericValue("tol", 1e-8);
  app->Options()->SetNumericValue("constr_viol_tol", 1e-10);
  app->Options()->SetNumericValue("bound_relax_factor", 0.0);
  app->Options()->SetStringValue("mu_strategy", "adaptive");
  if (term.hasDeadline())
    app->Options()->SetNumericValue("max_cpu_time", std::max(1e-3, term.remainingSeconds()));
  if (app->Initialize() != Ipopt::Solve_Succeeded) {
    out.status = "ipopt initialisation failed";
    return out;
  }
  const Ipopt::ApplicationReturnStatus st = app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(nlp)));
  out.status = std::string("ipopt: ") + statusText(st);
  out.iterations = nlp->iterations;
  // Any returned point is only a candidate: the caller tests it and keeps it only when
  // it is shorter and passes the collision test.
  out.solved = !nlp->result.empty();
  out.path = nlp->result;
  return out;
}

}  // namespace duet::planners::detail
