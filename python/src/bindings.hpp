#pragma once
// (Private to python/src.) The pieces of the `taut._core` module, defined in bind_*.cpp.

#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>

namespace taut::python {

namespace py = pybind11;

/// A JSON value as the Python object json.loads would make.
py::object to_python(const nlohmann::json& j);

void bind_link(py::module_& m);  ///< Link, read, make, measure
void bind_runs(py::module_& m);  ///< tighten, identify, the atlas database
void bind_fem(py::module_& m);   ///< mesh, adsorb, inflate

}  // namespace taut::python
