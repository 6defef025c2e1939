// duet's Python module: the LP / MILP / TSP engine through milp's public calls
// (lp_model.h, lp_solve.h, mip_solver.h, mps.h, tsp/atsp_solver.h).
#include <pybind11/stl/filesystem.h>

#include <cmath>

#include "bindings.h"
#include "duet/milp/errors.h"
#include "duet/milp/lp_model.h"
#include "duet/milp/lp_solve.h"
#include "duet/milp/mps.h"

namespace duet::python {
namespace {

using milp::kInf;
using milp::LpModel;

// A vector of n numbers: `h` (a sequence, or a scalar broadcast), or `fill` when None.
std::vector<double> vectorOr(const py::handle& h, std::size_t n, double fill, const char* what) {
  if (h.is_none()) return std::vector<double>(n, fill);
  if (py::isinstance<py::float_>(h) || py::isinstance<py::int_>(h))
    return std::vector<double>(n, h.cast<double>());
  std::vector<double> v = toDoubles(h);
  if (v.size() != n)
    throw milp::ModelError(std::string(what) + " has " + std::to_string(v.size()) + " entries, expected " +
                           std::to_string(n));
  return v;
}

// A (CSC) of a scipy.sparse matrix (any format) or a dense 2-D array.
milp::SparseMatrix toSparse(const py::handle& a) {
  milp::SparseMatrix m;
  if (py::hasattr(a, "tocsc")) {
    py::object csc = a.attr("tocsc")();
    csc = csc.attr("copy")();
    csc.attr("sum_duplicates")();
    py::tuple shape = csc.attr("shape");
    m.rows = shape[0].cast<int>();
    m.cols = shape[1].cast<int>();
    auto indptr =
        py::array_t<long long, py::array::c_style | py::array::forcecast>::ensure(csc.attr("indptr"));
    auto indices =
        py::array_t<long long, py::array::c_style | py::array::forcecast>::ensure(csc.attr("indices"));
    auto data = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(csc.attr("data"));
    // Explicit zeros are not stored (the engine's convention, mps.h).
    m.start.assign(1, 0);
    for (int j = 0; j < m.cols; ++j) {
      for (long long e = indptr.data()[j]; e < indptr.data()[j + 1]; ++e) {
        if (data.data()[e] == 0.0) continue;
        m.index.push_back(static_cast<int>(indices.data()[e]));
        m.value.push_back(data.data()[e]);
      }
      m.start.push_back(static_cast<int>(m.index.size()));
    }
    return m;
  }
  auto d = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
  if (!d || d.ndim() != 2) throw py::value_error("A must be a scipy.sparse matrix or a 2-D array");
  m.rows = static_cast<int>(d.shape(0));
  m.cols = static_cast<int>(d.shape(1));
  auto r = d.unchecked<2>();
  m.start.assign(1, 0);
  for (py::ssize_t j = 0; j < d.shape(1); ++j) {
    for (py::ssize_t i = 0; i < d.shape(0); ++i)
      if (r(i, j) != 0.0) {
        m.index.push_back(static_cast<int>(i));
        m.value.push_back(r(i, j));
      }
    m.start.push_back(static_cast<int>(m.index.size()));
  }
  return m;
}

// The model argument of lp / milp: an LpModel or the path of an MPS file.
LpModel toModel(const py::handle& h) {
  if (py::isinstance<LpModel>(h)) return h.cast<LpModel>();
  return milp::readMps(toFsPath(h));
}

double limitOrNone(std::optional<double> s) { return s ? *s : 1e30; }

}  // namespace

void bindEngine(py::module_& m) {
  py::class_<LpModel>(
      m, "LpModel",
      "An LP / MILP:  min (or max) c x + offset  s.t.  row_lower <= A x <= row_upper,  col_lower "
      "<= x <= col_upper,  x_j integer where integrality[j]. A is a scipy.sparse matrix or a dense "
      "2-D array; bounds are arrays or scalars (None: rows free, columns [0, +inf)).")
      .def(py::init([](py::handle c, py::handle a, py::handle row_lower, py::handle row_upper,
                       py::handle col_lower, py::handle col_upper, py::handle integrality,
                       const std::string& sense, double offset, const std::string& name) {
             LpModel model;
             model.name = name;
             model.offset = offset;
             if (sense == "min" || sense == "minimize")
               model.sense = milp::ObjSense::kMinimize;
             else if (sense == "max" || sense == "maximize")
               model.sense = milp::ObjSense::kMaximize;
             else
               throw milp::ModelError("sense must be 'min' or 'max', not '" + sense + "'");
             model.cost = toDoubles(c);
             const std::size_t n = model.cost.size();
             model.a = toSparse(a);
             if (static_cast<std::size_t>(model.a.cols) != n)
               throw milp::ModelError("A has " + std::to_string(model.a.cols) + " columns, c has " +
                                      std::to_string(n) + " entries");
             const auto rows = static_cast<std::size_t>(model.a.rows);
             model.row_lower = vectorOr(row_lower, rows, -kInf, "row_lower");
             model.row_upper = vectorOr(row_upper, rows, kInf, "row_upper");
             model.col_lower = vectorOr(col_lower, n, 0.0, "col_lower");
             model.col_upper = vectorOr(col_upper, n, kInf, "col_upper");
             model.is_integer.assign(n, 0);
             if (!integrality.is_none()) {
               const std::vector<double> v = vectorOr(integrality, n, 0.0, "integrality");
               for (std::size_t j = 0; j < n; ++j) model.is_integer[j] = v[j] != 0.0 ? 1 : 0;
             }
             model.validate();
             return model;
           }),
           py::arg("c"), py::arg("A"), py::arg("row_lower") = py::none(), py::arg("row_upper") = py::none(),
           py::arg("col_lower") = py::none(), py::arg("col_upper") = py::none(),
           py::arg("integrality") = py::none(), py::arg("sense") = "min", py::arg("offset") = 0.0,
           py::arg("name") = "")
      .def_readwrite("name", &LpModel::name)
      .def_property_readonly(
          "sense", [](const LpModel& l) { return l.sense == milp::ObjSense::kMinimize ? "min" : "max"; })
      .def_readonly("offset", &LpModel::offset)
      .def_property_readonly("num_rows", &LpModel::numRows)
      .def_property_readonly("num_cols", &LpModel::numCols)
      .def_property_readonly("c", [](const LpModel& l) { return toArray(l.cost); })
      .def_property_readonly("row_lower", [](const LpModel& l) { return toArray(l.row_lower); })
      .def_property_readonly("row_upper", [](const LpModel& l) { return toArray(l.row_upper); })
      .def_property_readonly("col_lower", [](const LpModel& l) { return toArray(l.col_lower); })
      .def_property_readonly("col_upper", [](const LpModel& l) { return toArray(l.col_upper); })
      .def_property_readonly("integrality",
                             [](const LpModel& l) {
                               py::array_t<bool> a(static_cast<py::ssize_t>(l.is_integer.size()));
                               for (std::size_t j = 0; j < l.is_integer.size(); ++j)
                                 a.mutable_data()[j] = l.is_integer[j] != 0;
                               return a;
                             })
      .def_property_readonly(
          "A",
          [](const LpModel& l) {
            py::module_ sparse = py::module_::import("scipy.sparse");
            py::array_t<double> data = toArray(l.a.value);
            py::array_t<int> indices(static_cast<py::ssize_t>(l.a.index.size()));
            std::copy(l.a.index.begin(), l.a.index.end(), indices.mutable_data());
            py::array_t<int> indptr(static_cast<py::ssize_t>(l.a.start.size()));
            std::copy(l.a.start.begin(), l.a.start.end(), indptr.mutable_data());
            return sparse.attr("csc_matrix")(py::make_tuple(data, indices, indptr),
                                             py::arg("shape") = py::make_tuple(l.a.rows, l.a.cols));
          },
          "The constraint matrix as a scipy.sparse.csc_matrix (needs scipy).")
      .def_readonly("col_names", &LpModel::col_names)
      .def_readonly("row_names", &LpModel::row_names)
      .def("__repr__", [](const LpModel& l) {
        return "LpModel('" + l.name + "', " + std::to_string(l.numRows()) + " rows, " +
               std::to_string(l.numCols()) + " columns, " + std::to_string(l.a.nonzeros()) + " nonzeros)";
      });

  m.def(
      "read_mps", [](const std::filesystem::path& path) { return milp::readMps(path); }, py::arg("path"),
      "Read an MPS file (fixed or free) into an LpModel.");
  m.def(
      "write_mps",
      [](const std::filesystem::path& path, const LpModel& model) { milp::writeMps(model, path); },
      py::arg("path"), py::arg("model"), "Write an LpModel as MPS.");

  py::class_<milp::LpSolveResult>(
      m, "LpResult",
      "What lp() returns: status, objective (None unless optimal), x, duals (row "
      "multipliers y), reduced_costs (c - A^T y), row_activity (A x), iterations.")
      .def_property_readonly("status", [](const milp::LpSolveResult& r) { return statusName(r.lp.status); })
      .def_property_readonly("objective",
                             [](const milp::LpSolveResult& r) {
                               return floatOrNone(r.lp.status == milp::LpStatus::kOptimal, r.lp.objective);
                             })
      .def_property_readonly("x", [](const milp::LpSolveResult& r) { return toArray(r.lp.solution.x); })
      .def_property_readonly("duals",
                             [](const milp::LpSolveResult& r) { return toArray(r.lp.solution.row_dual); })
      .def_property_readonly("reduced_costs",
                             [](const milp::LpSolveResult& r) { return toArray(r.lp.solution.col_dual); })
      .def_property_readonly("row_activity",
                             [](const milp::LpSolveResult& r) { return toArray(r.lp.solution.row_activity); })
      .def_property_readonly("iterations", [](const milp::LpSolveResult& r) { return r.lp.iterations; })
      .def_property_readonly("time_s", [](const milp::LpSolveResult& r) { return r.lp.time_s; })
      .def("__repr__", [](const milp::LpSolveResult& r) {
        return "LpResult(" + statusName(r.lp.status) + ", objective " + std::to_string(r.lp.objective) + ")";
      });

  m.def(
      "lp",
      [](py::handle model_arg, bool presolve, std::optional<double> time_limit,
         std::optional<std::int64_t> iteration_limit) {
        const LpModel model = toModel(model_arg);
        milp::LpSolveOptions options;
        options.presolve = presolve;
        options.simplex.time_limit_s = limitOrNone(time_limit);
        if (iteration_limit) options.simplex.iteration_limit = *iteration_limit;
        return runInterruptible<milp::LpSolveResult>([&](const Termination& term) {
          options.simplex.termination = term;
          return milp::solveLp(model, options);
        });
      },
      py::arg("model"), py::kw_only(), py::arg("presolve") = true, py::arg("time_limit") = py::none(),
      py::arg("iteration_limit") = py::none(),
      "Solve the LP relaxation of `model` (an LpModel or an MPS file path) by the dual simplex (`duet lp`).");

  py::class_<milp::MipResult>(
      m, "MilpResult",
      "What milp() returns: status, objective and x (None without a solution), bound, gap, "
      "nodes, time_s.")
      .def_property_readonly("status", [](const milp::MipResult& r) { return statusName(r.status); })
      .def_readonly("has_solution", &milp::MipResult::has_solution)
      .def_property_readonly(
          "objective", [](const milp::MipResult& r) { return floatOrNone(r.has_solution, r.objective); })
      .def_property_readonly("x",
                             [](const milp::MipResult& r) -> py::object {
                               return r.has_solution ? py::object(toArray(r.x)) : py::object(py::none());
                             })
      .def_readonly("bound", &milp::MipResult::bound)
      .def_readonly("gap", &milp::MipResult::gap)
      .def_readonly("nodes", &milp::MipResult::nodes)
      .def_readonly("lp_iterations", &milp::MipResult::lp_iterations)
      .def_readonly("cuts_added", &milp::MipResult::cuts_added)
      .def_readonly("time_s", &milp::MipResult::time_s)
      .def("__repr__", [](const milp::MipResult& r) {
        return "MilpResult(" + statusName(r.status) + ", objective " + std::to_string(r.objective) + ")";
      });

  m.def(
      "milp",
      [](py::handle model_arg, std::optional<double> time_limit, std::optional<std::int64_t> node_limit,
         double relative_gap, double absolute_gap) {
        const LpModel model = toModel(model_arg);
        milp::MipSolver::Options options;
        options.time_limit_s = limitOrNone(time_limit);
        if (node_limit) options.node_limit = *node_limit;
        options.relative_gap = relative_gap;
        options.absolute_gap = absolute_gap;
        return runInterruptible<milp::MipResult>([&](const Termination& term) {
          options.termination = term;
          milp::MipSolver solver(options);
          return solver.solve(model);
        });
      },
      py::arg("model"), py::kw_only(), py::arg("time_limit") = py::none(), py::arg("node_limit") = py::none(),
      py::arg("relative_gap") = 1e-6, py::arg("absolute_gap") = 1e-6,
      "Solve `model` (an LpModel or an MPS file path) with its integrality by branch-and-cut (`duet milp`).");

  py::class_<milp::tsp::TspResult>(
      m, "TspResult",
      "What tsp() returns: status, tour (node list from start), length (None without "
      "a tour), bound, method, nodes, time_s.")
      .def_property_readonly("status", [](const milp::tsp::TspResult& r) { return statusName(r.status); })
      .def_readonly("tour", &milp::tsp::TspResult::tour)
      .def_property_readonly(
          "length", [](const milp::tsp::TspResult& r) { return floatOrNone(!r.tour.empty(), r.length); })
      .def_readonly("bound", &milp::tsp::TspResult::bound)
      .def_property_readonly("method", [](const milp::tsp::TspResult& r) { return r.stats.method; })
      .def_property_readonly("nodes", [](const milp::tsp::TspResult& r) { return r.stats.nodes; })
      .def_property_readonly("time_s", [](const milp::tsp::TspResult& r) { return r.stats.time_s; })
      .def("__repr__", [](const milp::tsp::TspResult& r) {
        return "TspResult(" + statusName(r.status) + ", length " + std::to_string(r.length) + ")";
      });

  m.def(
      "tsp",
      [](py::handle cost_arg, int start, std::optional<double> time_limit) {
        auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(cost_arg);
        if (!a || a.ndim() != 2 || a.shape(0) != a.shape(1))
          throw py::value_error("the cost matrix must be a square 2-D array (numpy.inf: forbidden arc)");
        const int n = static_cast<int>(a.shape(0));
        milp::tsp::CostMatrix cost(n);
        auto r = a.unchecked<2>();
        for (int i = 0; i < n; ++i)
          for (int j = 0; j < n; ++j) cost(i, j) = r(i, j);
        milp::tsp::TspSolver::Options options;
        options.start = start;
        options.time_limit_s = limitOrNone(time_limit);
        return runInterruptible<milp::tsp::TspResult>([&](const Termination& term) {
          options.termination = term;
          return milp::tsp::TspSolver::solve(cost, options);
        });
      },
      py::arg("cost"), py::kw_only(), py::arg("start") = 0, py::arg("time_limit") = py::none(),
      "Exact (asymmetric) TSP over a dense cost matrix, cost[i, j] the arc i -> j (`duet tsp`).");
}

}  // namespace duet::python
