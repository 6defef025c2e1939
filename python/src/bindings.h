// duet's Python module (`import duet`): what the translation units of python/src share.
//
// The module binds the facade (duet/duet.h) and the engine's public calls (milp/), never
// the internals. Conventions of every binding:
//   * statuses are strings (statusName below), never Python enums;
//   * a call that runs an algorithm releases the GIL and, called from Python's main
//     thread, lets Ctrl-C stop it through its duet::Termination (InterruptScope): the
//     call returns what the algorithm had, then KeyboardInterrupt is raised with that
//     result as its `result` attribute;
//   * paths and vectors are NumPy arrays (copies; assigning a new array replaces them);
//   * duet::Error becomes duet.Error, duet::InputError duet.InputError (with file,
//     pointer, reason and value for core::InputError), duet::InternalError
//     duet.InternalError.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl_bind.h>

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "duet/duet.h"
#include "duet/milp/lp_solution.h"
#include "duet/milp/mip_solver.h"
#include "duet/milp/tsp/atsp_solver.h"

// The lists of a problem and of a solution are bound as Python list types with
// reference semantics (problem.objects[0].radius = 0.1 changes the problem).
PYBIND11_MAKE_OPAQUE(std::vector<duet::core::Arm>)
PYBIND11_MAKE_OPAQUE(std::vector<duet::core::Object>)
PYBIND11_MAKE_OPAQUE(std::vector<duet::core::Obstacle>)
PYBIND11_MAKE_OPAQUE(std::vector<duet::core::Block>)
PYBIND11_MAKE_OPAQUE(std::vector<duet::core::Operation>)

namespace duet::python {

namespace py = pybind11;

// ---- statuses as strings: the one place that names them --------------------------------
inline std::string statusName(core::SolveStatus s) { return std::string(duet::toString(s)); }
inline std::string statusName(milp::LpStatus s) { return std::string(duet::toString(s)); }
inline std::string statusName(milp::MipStatus s) { return std::string(duet::toString(s)); }
inline std::string statusName(milp::tsp::TspStatus s) { return std::string(duet::toString(s)); }

// ---- Ctrl-C ------------------------------------------------------------------------------

/// While alive, SIGINT requests `flag` instead of raising KeyboardInterrupt in Python
/// (Python's own handler cannot run while the main thread is inside C++). Installed only
/// when constructed on Python's main thread and SIGINT is not ignored; several scopes
/// may be alive at once (calls from several threads), the handler requests every flag.
/// The previous handler is restored when the last scope ends. Needs the GIL to construct.
class InterruptScope {
 public:
  explicit InterruptScope(CancelFlag& flag);
  ~InterruptScope();
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;

 private:
  CancelFlag& flag_;
  int slot_ = -1;
};

/// Raise KeyboardInterrupt (with `result` as its attribute) when `flag` was requested.
void raiseIfInterrupted(const CancelFlag& flag, const py::object& result);

/// Run `call` with the GIL released under an InterruptScope for a fresh flag, pass
/// the flag's termination in; afterwards raise KeyboardInterrupt if Ctrl-C came.
template <typename Result, typename Call>
py::object runInterruptible(Call call) {
  CancelFlag flag;
  py::object out;
  {
    InterruptScope scope(flag);
    Result result;
    {
      py::gil_scoped_release release;
      result = call(Termination::onCancel(&flag));
    }
    out = py::cast(std::move(result));
  }
  raiseIfInterrupted(flag, out);
  return out;
}

// ---- small conversions -------------------------------------------------------------------
/// A 1-D float64 array (copy) of `v`.
py::array_t<double> toArray(const std::vector<double>& v);
/// A 1-D sequence / array of floats.
std::vector<double> toDoubles(const py::handle& seq);
/// A str or os.PathLike argument as a path (os.fspath).
std::filesystem::path toFsPath(const py::handle& h);
/// A float or None for NaN / +-infinity sentinels chosen by the caller.
py::object floatOrNone(bool present, double value);

/// Part of the module, one per translation unit.
void bindErrors(py::module_& m);
void bindModel(py::module_& m);
void bindSolve(py::module_& m);
void bindEngine(py::module_& m);

}  // namespace duet::python
