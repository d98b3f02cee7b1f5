#pragma once
// The extension sph._core: sph.run's runner (run.cpp) and the library's classes (simulation.cpp).
#include <sph/collective.hpp>

#include <pybind11/pybind11.h>

#include <memory>

namespace sph::python {

namespace py = pybind11;

void bind_run(py::module_& m);
void bind_simulation(py::module_& m);

/// The ranks mpirun (or srun) started this interpreter on, or null (run.cpp).
std::shared_ptr<Collective> interpreter_ranks();

/// Polls Python's signal handlers (Ctrl-C) from a loop that runs with the GIL released, at most
/// every `interval` wall seconds: true once a handler raised; the exception is then kept and
/// rethrow() raises it in Python once the loop is over (with the GIL held again).
class SignalPoll {
 public:
  explicit SignalPoll(double interval = 0.1);
  bool interrupted();
  /// Keeps the Python exception being handled now (call with the GIL held, inside a catch).
  void keep(py::error_already_set& e);
  bool has_error() const { return error_ != nullptr; }
  /// Starts a new loop: the next interrupted() polls at once.
  void reset() { last_ = 0; }
  void rethrow();
  ~SignalPoll();

 private:
  double interval_;
  double last_ = 0;
  PyObject *type_ = nullptr, *value_ = nullptr, *trace_ = nullptr;
  const void* error_ = nullptr;
};

}  // namespace sph::python
