// taut._core: the library's entry points for Python (the package taut re-exports them).

#include <malloc.h>
#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "taut/io/parse_error.hpp"

namespace taut::python {

py::object to_python(const nlohmann::json& j) {
  // Never destroyed: a static py::object would be released after the interpreter is gone.
  static auto* loads = new py::object(py::module_::import("json").attr("loads"));
  return (*loads)(j.dump());
}

}  // namespace taut::python

PYBIND11_MODULE(_core, m) {
  namespace py = pybind11;
  m.doc() = "taut: shapes of thick, self-avoiding curves (the library's bindings; use the package taut)";
  m.attr("__version__") = TAUT_VERSION;
  // Bad input is a ValueError with the library's "FILE:LINE: what was expected".
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const taut::io::ParseError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  // The tightener allocates and frees large temporaries every step; in the interpreter's heap
  // glibc then gives the top of the heap back and takes it again each time (900 brk calls and
  // page faults: trefoil150 took 2.7 CPU s from Python, 1.8 in the CLI, whose main() sets its
  // malloc thresholds for the same reason). A 64 MiB top pad keeps it (docs/benchmarks.md).
  mallopt(M_TOP_PAD, 64 << 20);
  taut::python::bind_link(m);
  taut::python::bind_runs(m);
  taut::python::bind_fem(m);
}
