#pragma once
// (Private to python/src.) The pieces of the `taut._core` module, defined in bind_*.cpp.

#include <pybind11/pybind11.h>

#include <functional>
#include <nlohmann/json.hpp>
#include <optional>

namespace taut::python {

namespace py = pybind11;

/// A JSON value as the Python object json.loads would make.
py::object to_python(const nlohmann::json& j);

/// How a long run that has released the GIL hears from Python between its steps: Ctrl-C, or a
/// callable that raises or returns False. keep_going() takes the GIL; rethrow() after the run,
/// with the GIL held, raises what was caught (KeyboardInterrupt, or the callable's exception).
struct Interruptions {
  std::optional<py::error_already_set> raised;
  bool stopped = false;  ///< the callable returned False (no exception: the run ends "interrupted")

  bool keep_going(const std::function<bool()>& ask = {}) {
    py::gil_scoped_acquire gil;
    try {
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
      if (ask && !ask()) stopped = true;
    } catch (py::error_already_set& e) {
      raised.emplace(std::move(e));
    }
    return !raised && !stopped;
  }
  void rethrow() {
    if (raised) throw std::move(*raised);
  }
};

void bind_link(py::module_& m);  ///< Link, read, make, measure
void bind_runs(py::module_& m);  ///< tighten, identify, the atlas database
void bind_fem(py::module_& m);   ///< mesh, adsorb, inflate

}  // namespace taut::python
