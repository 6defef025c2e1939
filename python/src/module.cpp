// duet's Python module: the module definition, the exceptions, Ctrl-C handling and the
// small conversions every part uses (bindings.h).
#include <array>
#include <atomic>
#include <csignal>
#include <mutex>

#include "bindings.h"
#include "duet/core/errors.h"

namespace duet::python {
namespace {

// ---- Ctrl-C: one process-wide SIGINT handler requesting every registered flag -----------
constexpr int kSlots = 64;
std::array<std::atomic<CancelFlag*>, kSlots> g_slots{};
std::mutex g_mutex;  // guards the fields below (never taken by the handler)
int g_active = 0;
bool g_installed = false;
struct sigaction g_previous {};

extern "C" void onSigint(int) {
  // Async-signal-safe: lock-free atomic loads and stores, signal() and raise() only.
  // A second Ctrl-C while a flag is still set (the call has not returned yet) ends the
  // process as an unhandled SIGINT does, like the command's handler (termination.h).
  bool again = false;
  for (auto& slot : g_slots) {
    CancelFlag* f = slot.load(std::memory_order_relaxed);
    if (!f) continue;
    again = again || f->requested();
    f->request();
  }
  if (again) {
    std::signal(SIGINT, SIG_DFL);
    std::raise(SIGINT);
  }
}

bool onMainThread() {
  py::module_ threading = py::module_::import("threading");
  return threading.attr("current_thread")().is(threading.attr("main_thread")());
}

PyObject* g_error = nullptr;
PyObject* g_input_error = nullptr;
PyObject* g_internal_error = nullptr;

void setError(PyObject* type, const char* message, py::dict fields) {
  py::object exc = py::reinterpret_steal<py::object>(PyObject_CallFunction(type, "s", message));
  if (!exc) return;  // the Python error of the failed call stays set
  for (auto item : fields) exc.attr(item.first) = item.second;
  PyErr_SetObject(type, exc.ptr());
}

}  // namespace

InterruptScope::InterruptScope(CancelFlag& flag) : flag_(flag) {
  if (!onMainThread()) return;
  std::lock_guard<std::mutex> lock(g_mutex);
  for (int i = 0; i < kSlots; ++i) {
    CancelFlag* expected = nullptr;
    if (g_slots[static_cast<std::size_t>(i)].compare_exchange_strong(expected, &flag_)) {
      slot_ = i;
      break;
    }
  }
  if (slot_ < 0) return;  // more concurrent calls than slots: this one ignores Ctrl-C
  if (g_active++ == 0) {
    struct sigaction previous {};
    sigaction(SIGINT, nullptr, &previous);
    g_installed = previous.sa_handler != SIG_IGN;
    if (g_installed) {
      struct sigaction ours {};
      ours.sa_handler = onSigint;
      sigemptyset(&ours.sa_mask);
      sigaction(SIGINT, &ours, &g_previous);
    }
  }
}

InterruptScope::~InterruptScope() {
  if (slot_ < 0) return;
  std::lock_guard<std::mutex> lock(g_mutex);
  g_slots[static_cast<std::size_t>(slot_)].store(nullptr);
  if (--g_active == 0 && g_installed) {
    sigaction(SIGINT, &g_previous, nullptr);
    g_installed = false;
  }
}

void raiseIfInterrupted(const CancelFlag& flag, const py::object& result) {
  if (!flag.requested()) return;
  py::dict fields;
  fields["result"] = result;
  setError(PyExc_KeyboardInterrupt, "interrupted (Ctrl-C); the partial result is the exception's .result",
           fields);
  throw py::error_already_set();
}

py::array_t<double> toArray(const std::vector<double>& v) {
  py::array_t<double> a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

std::vector<double> toDoubles(const py::handle& seq) {
  py::array_t<double, py::array::c_style | py::array::forcecast> a =
      py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(seq);
  if (!a) throw py::type_error("expected a sequence of numbers");
  if (a.ndim() > 1) throw py::value_error("expected a 1-D sequence of numbers");
  return std::vector<double>(a.data(), a.data() + a.size());
}

std::filesystem::path toFsPath(const py::handle& h) {
  py::object p = py::module_::import("os").attr("fspath")(h);
  if (!py::isinstance<py::str>(p)) throw py::type_error("expected a str or os.PathLike path");
  return std::filesystem::path(p.cast<std::string>());
}

py::object floatOrNone(bool present, double value) {
  return present ? py::object(py::float_(value)) : py::none();
}

void bindErrors(py::module_& m) {
  g_error = PyErr_NewExceptionWithDoc("duet.Error", "Base of every error duet raises on purpose.",
                                      PyExc_Exception, nullptr);
  py::tuple input_bases = py::make_tuple(py::handle(g_error), py::handle(PyExc_ValueError));
  g_input_error = PyErr_NewExceptionWithDoc(
      "duet.InputError",
      "Bad input: a file, a field, a value or an argument. For problem and solution files the attributes "
      "file, pointer (JSON pointer), reason and value name the offending field (None otherwise).",
      input_bases.ptr(), nullptr);
  py::tuple internal_bases = py::make_tuple(py::handle(g_error), py::handle(PyExc_RuntimeError));
  g_internal_error = PyErr_NewExceptionWithDoc(
      "duet.InternalError", "A broken invariant inside duet (a bug).", internal_bases.ptr(), nullptr);
  m.add_object("Error", py::handle(g_error));
  m.add_object("InputError", py::handle(g_input_error));
  m.add_object("InternalError", py::handle(g_internal_error));

  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const core::InputError& e) {
      py::dict f;
      f["file"] = e.file();
      f["pointer"] = e.pointer();
      f["reason"] = e.reason();
      f["value"] = e.value().empty() ? py::object(py::none()) : py::object(py::str(e.value()));
      setError(g_input_error, e.what(), f);
    } catch (const duet::InputError& e) {
      py::dict f;
      f["file"] = py::none();
      f["pointer"] = py::none();
      f["reason"] = py::str(e.what());
      f["value"] = py::none();
      setError(g_input_error, e.what(), f);
    } catch (const duet::InternalError& e) {
      setError(g_internal_error, e.what(), py::dict());
    } catch (const duet::Error& e) {
      setError(g_error, e.what(), py::dict());
    }
  });
}

}  // namespace duet::python

PYBIND11_MODULE(_duet, m) {
  namespace dp = duet::python;
  m.doc() = "duet: two-arm tabletop rearrangement planning and its LP/MILP/TSP engine (docs/python.md)";
  dp::bindErrors(m);
  dp::bindModel(m);
  dp::bindSolve(m);
  dp::bindEngine(m);
}
