#include "duet/core/rearrangement_milp.h"

#include <array>
#include <cmath>
#include <map>
#include <string>
#include <utility>

#include "duet/core/errors.h"
#include "duet/core/transfer_graph.h"

namespace duet::core {

namespace {

bool sharesObject(const Transfer& a, const Transfer& b) {
  for (int x : a.object) {
    if (x == kIdle) continue;
    for (int y : b.object) {
      if (x == y) return true;
    }
  }
  return false;
}

// Lazy [I]: rows (*) of rearrangement_milp.h for cycles / support components avoiding S.
class SubtourHandler final : public milp::ConstraintHandler {
 public:
  SubtourHandler(const RearrangementMilp& m, bool separate_fractional) : m_(m), separate_(separate_fractional) {
    const int v = static_cast<int>(m.vertices.size());
    out_.resize(static_cast<std::size_t>(v));
    in_.resize(static_cast<std::size_t>(v));
    for (std::size_t j = 0; j < m.arcs.size(); ++j) {
      out_[static_cast<std::size_t>(m.arcs[j].first)].push_back(static_cast<int>(j));
      in_[static_cast<std::size_t>(m.arcs[j].second)].push_back(static_cast<int>(j));
    }
  }
  std::string name() const override { return "rearrangement-subtour"; }

  std::vector<milp::ConstraintRow> check(const milp::CheckContext& c) override { return rowsFor(c.x, 0.5, true); }
  std::vector<milp::ConstraintRow> separate(const milp::SeparateContext& c) override {
    if (!separate_) return {};
    return rowsFor(c.x, 0.5, false);
  }

 private:
  // Components (weakly connected, over arcs with x > threshold) not containing S.
  std::vector<milp::ConstraintRow> rowsFor(std::span<const double> x, double threshold, bool integer) {
    const int nv = static_cast<int>(m_.vertices.size());
    std::vector<int> comp(static_cast<std::size_t>(nv), -1);
    std::vector<std::vector<int>> adj(static_cast<std::size_t>(nv));
    for (std::size_t j = 0; j < m_.arcs.size(); ++j) {
      if (x[j] <= threshold) continue;
      adj[static_cast<std::size_t>(m_.arcs[j].first)].push_back(m_.arcs[j].second);
      adj[static_cast<std::size_t>(m_.arcs[j].second)].push_back(m_.arcs[j].first);
    }
    std::vector<milp::ConstraintRow> rows;
    int next = 0;
    for (int s = 0; s < nv; ++s) {
      if (comp[static_cast<std::size_t>(s)] >= 0 || adj[static_cast<std::size_t>(s)].empty()) continue;
      std::vector<int> members{s};
      comp[static_cast<std::size_t>(s)] = next;
      for (std::size_t k = 0; k < members.size(); ++k) {
        for (int w : adj[static_cast<std::size_t>(members[k])]) {
          if (comp[static_cast<std::size_t>(w)] < 0) {
            comp[static_cast<std::size_t>(w)] = next;
            members.push_back(w);
          }
        }
      }
      const int id = next++;
      if (comp[0] == id) continue;  // contains S
      // x(delta+(T)) >= x(delta-(k)) for each k in T (checked for violation).
      std::vector<int> leave_cols;
      double leave = 0.0;
      for (int u : members) {
        for (int j : out_[static_cast<std::size_t>(u)]) {
          if (comp[static_cast<std::size_t>(m_.arcs[static_cast<std::size_t>(j)].second)] != id) {
            leave_cols.push_back(j);
            leave += x[static_cast<std::size_t>(j)];
          }
        }
      }
      for (int k : members) {
        double enter = 0.0;
        for (int j : in_[static_cast<std::size_t>(k)]) enter += x[static_cast<std::size_t>(j)];
        if (!integer && enter - leave < 1e-4) continue;
        if (integer && enter - leave < 0.5) continue;
        milp::ConstraintRow row;
        row.cols = leave_cols;
        row.values.assign(leave_cols.size(), 1.0);
        for (int j : in_[static_cast<std::size_t>(k)]) {
          row.cols.push_back(j);
          row.values.push_back(-1.0);
        }
        row.lower = 0.0;
        row.upper = milp::kInf;
        rows.push_back(std::move(row));
      }
    }
    return rows;
  }

  const RearrangementMilp& m_;
  bool separate_;
  std::vector<std::vector<int>> out_, in_;
};

// The columns of the tour S -> plan -> S, or empty when an arc of it is not in the model.
std::vector<double> tourColumns(const RearrangementMilp& m, const Plan& plan) {
  std::map<std::pair<int, int>, int> arc_index;
  for (std::size_t j = 0; j < m.arcs.size(); ++j) arc_index.emplace(m.arcs[j], static_cast<int>(j));
  std::map<std::array<int, kNumArms>, int> vertex_index;
  for (std::size_t v = 1; v < m.vertices.size(); ++v) vertex_index.emplace(m.vertices[v].object, static_cast<int>(v));
  std::vector<double> x(static_cast<std::size_t>(m.model.numCols()), 0.0);
  int prev = 0;
  auto step = [&](int next) {
    const auto it = arc_index.find({prev, next});
    if (it == arc_index.end()) return false;
    x[static_cast<std::size_t>(it->second)] = 1.0;
    prev = next;
    return true;
  };
  for (const Transfer& t : plan.transfers) {
    const auto it = vertex_index.find(t.object);
    if (it == vertex_index.end() || !step(it->second)) return {};
  }
  if (!step(0)) return {};
  return x;
}

}  // namespace

milp::MipSolver::Options defaultMilpSolverOptions() {
  milp::MipSolver::Options o;
  o.plunge_gap_fraction = 0.0;
  return o;
}

RearrangementMilp buildRearrangementMilp(MotionCosts& costs, PlanSpace space, SubtourFormulation subtours) {
  RearrangementMilp r;
  const Problem& p = costs.problem();
  const int n = p.numObjects();
  if (auto why = spaceInfeasibility(p, space)) {
    r.infeasible = *why;
    return r;
  }
  r.vertices.push_back(kHome);
  std::vector<double> tcost{0.0};
  for (const Transfer& t : possibleTransfers(p, space)) {
    const double c = costs.transfer(t);
    if (!std::isfinite(c)) continue;
    r.vertices.push_back(t);
    tcost.push_back(c);
  }
  const int nv = static_cast<int>(r.vertices.size());
  std::vector<double> arc_cost;
  for (int u = 0; u < nv; ++u) {
    for (int v = 0; v < nv; ++v) {
      if (u == v) continue;
      const Transfer& a = r.vertices[static_cast<std::size_t>(u)];
      const Transfer& b = r.vertices[static_cast<std::size_t>(v)];
      if (u != 0 && v != 0 && sharesObject(a, b)) continue;
      const double m = costs.transit(a, b);
      if (!std::isfinite(m)) continue;
      r.arcs.emplace_back(u, v);
      arc_cost.push_back(tcost[static_cast<std::size_t>(u)] + m);
    }
  }
  milp::LpModel& model = r.model;
  model.name = "duet-rearrangement";
  // Rows: 0..nv-1 flow balance in - out = 0 (S included); nv..2nv-1: in-degree (S: = 1,
  // transfers <= 1); then objects; then the idle row.
  const int row_in0 = nv;
  const int row_obj0 = 2 * nv;
  const bool idle_row = space == PlanSpace::kPaired && n % 2 == 1;
  for (int v = 0; v < nv; ++v) {
    model.row_lower.push_back(0.0);
    model.row_upper.push_back(0.0);
    model.row_names.push_back("flow_" + std::to_string(v));
  }
  for (int v = 0; v < nv; ++v) {
    model.row_lower.push_back(v == 0 ? 1.0 : 0.0);
    model.row_upper.push_back(1.0);
    model.row_names.push_back("indeg_" + std::to_string(v));
  }
  for (int o = 0; o < n; ++o) {
    model.row_lower.push_back(1.0);
    model.row_upper.push_back(1.0);
    model.row_names.push_back("cover_" + std::to_string(o));
  }
  if (idle_row) {
    model.row_lower.push_back(1.0);
    model.row_upper.push_back(1.0);
    model.row_names.push_back("one_idle");
  }
  // MTZ (export only): one row per arc between transfers, after the rows above. The rows
  // are declared first and filled column by column (LpModel::addRow would copy the whole
  // matrix per row: minutes at n = 13).
  const bool mtz = subtours == SubtourFormulation::kCompactMtz && n > 0;
  std::vector<int> mtz_row(r.arcs.size(), -1);
  std::vector<std::vector<int>> order_rows(static_cast<std::size_t>(nv));
  std::vector<std::vector<double>> order_vals(static_cast<std::size_t>(nv));
  if (mtz) {
    for (std::size_t j = 0; j < r.arcs.size(); ++j) {
      const auto [a, b] = r.arcs[j];
      if (a == 0 || b == 0) continue;
      mtz_row[j] = model.numRows();
      model.row_lower.push_back(-milp::kInf);
      model.row_upper.push_back(static_cast<double>(n - 1));
      model.row_names.push_back("mtz_" + std::to_string(j));
      order_rows[static_cast<std::size_t>(a)].push_back(mtz_row[j]);
      order_vals[static_cast<std::size_t>(a)].push_back(1.0);
      order_rows[static_cast<std::size_t>(b)].push_back(mtz_row[j]);
      order_vals[static_cast<std::size_t>(b)].push_back(-1.0);
    }
  }
  model.a.rows = model.numRows();
  for (std::size_t j = 0; j < r.arcs.size(); ++j) {
    const auto [u, v] = r.arcs[j];
    const Transfer& b = r.vertices[static_cast<std::size_t>(v)];
    std::vector<int> rows{u, v, row_in0 + v};
    std::vector<double> vals{-1.0, 1.0, 1.0};
    if (v != 0) {
      for (int o : b.object) {
        if (o != kIdle) {
          rows.push_back(row_obj0 + o);
          vals.push_back(1.0);
        }
      }
      if (idle_row && (b.idle(0) || b.idle(1))) {
        rows.push_back(row_obj0 + n);
        vals.push_back(1.0);
      }
    }
    if (mtz_row[j] >= 0) {
      rows.push_back(mtz_row[j]);
      vals.push_back(static_cast<double>(n));
    }
    model.addColumn(arc_cost[j], 0.0, 1.0, rows, vals, "x_" + std::to_string(u) + "_" + std::to_string(v), true);
  }
  if (mtz) {
    for (int v = 1; v < nv; ++v) {
      model.addColumn(0.0, 1.0, static_cast<double>(n), order_rows[static_cast<std::size_t>(v)],
                      order_vals[static_cast<std::size_t>(v)], "u_" + std::to_string(v), false);
    }
  }
  return r;
}

Candidate MilpMethod::propose(MotionCosts& costs, PlanSpace space, const duet::Termination& term) {
  Candidate c;
  const int n = costs.problem().numObjects();
  if (n > options_.max_objects) {
    throw ModelError("milp: " + std::to_string(n) + " objects exceed max_objects = " +
                     std::to_string(options_.max_objects) + " (the model has O(n^4) arcs)");
  }
  if (n == 0) {
    c.status = SolveStatus::kSolved;
    c.cost = 0.0;
    c.tour_optimal = true;
    return c;
  }
  RearrangementMilp m = buildRearrangementMilp(costs, space, SubtourFormulation::kLazy);
  if (!m.infeasible.empty()) {
    c.status = SolveStatus::kInfeasible;
    c.message = m.infeasible;
    return c;
  }
  SubtourHandler handler(m, options_.separate_fractional);
  milp::MipSolver::Options so = options_.solver;
  so.time_limit_s = std::min(so.time_limit_s, term.remainingSeconds());
  so.termination = term;
  if (options_.start_from_tom && so.start_solution.empty()) {
    // Every cost TOM reads was read by buildRearrangementMilp already.
    TomMethod tom;
    const Candidate start = tom.propose(costs, space, term);
    if (start.status == SolveStatus::kSolved) so.start_solution = tourColumns(m, start.plan);
  }
  milp::MipSolver solver(so);
  solver.addHandler(handler);
  const milp::MipResult res = solver.solve(m.model);
  if (!res.has_solution) {
    if (res.status == milp::MipStatus::kInfeasible) {
      c.status = SolveStatus::kNoPlan;
      c.message = "the MILP is infeasible: no plan of the space avoids the impossible and failed motions";
    } else if (res.status == milp::MipStatus::kTimeLimit) {
      c.status = SolveStatus::kTimeLimit;
      c.message = "time limit in the MILP before a plan was found";
    } else if (res.status == milp::MipStatus::kInterrupted) {
      c.status = SolveStatus::kInterrupted;
      c.message = "interrupted in the MILP before a plan was found";
    } else {
      c.status = SolveStatus::kNoPlan;
      c.message = "the MILP solver stopped without a plan: " + std::string(duet::toString(res.status));
    }
    return c;
  }
  // Follow the successors from S.
  const int nv = static_cast<int>(m.vertices.size());
  std::vector<int> succ(static_cast<std::size_t>(nv), -1);
  for (std::size_t j = 0; j < m.arcs.size(); ++j) {
    if (res.x[j] > 0.5) succ[static_cast<std::size_t>(m.arcs[j].first)] = m.arcs[j].second;
  }
  Plan plan;
  for (int v = succ[0], guard = 0; v > 0 && guard <= nv; v = succ[static_cast<std::size_t>(v)], ++guard) {
    plan.transfers.push_back(m.vertices[static_cast<std::size_t>(v)]);
  }
  c.status = SolveStatus::kSolved;
  c.plan = std::move(plan);
  c.cost = res.objective;
  c.tour_optimal = res.status == milp::MipStatus::kOptimal;
  if (!c.tour_optimal) c.message = "MILP stopped with status " + std::string(duet::toString(res.status));
  c.stopped = res.status == milp::MipStatus::kTimeLimit || res.status == milp::MipStatus::kInterrupted;
  return c;
}

}  // namespace duet::core
