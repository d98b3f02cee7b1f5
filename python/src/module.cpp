#include "module.hpp"

#include "framework/parameters.hpp"

#include <chrono>

namespace sph::python {

namespace {
double wall_now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
}  // namespace

SignalPoll::SignalPoll(double interval) : interval_(interval), last_(wall_now()) {}

bool SignalPoll::interrupted() {
  if (error_) return true;
  const double now = wall_now();
  if (now - last_ < interval_) return false;
  last_ = now;
  py::gil_scoped_acquire gil;
  if (PyErr_CheckSignals() != 0) {
    PyErr_Fetch(&type_, &value_, &trace_);
    error_ = this;
    return true;
  }
  return false;
}

void SignalPoll::keep(py::error_already_set& e) {
  if (error_) return;
  // Give the exception back to the interpreter's error indicator and take it from there.
  e.restore();
  PyErr_Fetch(&type_, &value_, &trace_);
  error_ = this;
}

void SignalPoll::rethrow() {
  if (!error_) return;
  error_ = nullptr;
  PyErr_Restore(type_, value_, trace_);
  type_ = value_ = trace_ = nullptr;
  throw py::error_already_set();
}

SignalPoll::~SignalPoll() {
  if (type_ || value_ || trace_) {
    py::gil_scoped_acquire gil;
    Py_XDECREF(type_);
    Py_XDECREF(value_);
    Py_XDECREF(trace_);
  }
}

}  // namespace sph::python

PYBIND11_MODULE(_core, m) {
  namespace py = pybind11;
  m.doc() = "sph._core: the C++ side of the Python module sph (import sph, not this)";
  // Bad input (a key, type, range, file or folder): the command line's message, before any work.
  py::register_exception<sph::app::CaseError>(m, "CaseError", PyExc_ValueError);
  sph::python::bind_run(m);
  sph::python::bind_simulation(m);
}
