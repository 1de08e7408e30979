// taut.Link, taut.read, taut.make and Link.measure.

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <optional>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "taut/catalog/curve_spec.hpp"
#include "taut/io/curve_file.hpp"
#include "taut/report/figures_json.hpp"
#include "taut/thickness/smooth_bound.hpp"
#include "taut/thickness/thickness.hpp"

namespace taut::python {
namespace {

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

// One closure flag per component from True/False or a sequence of them.
std::vector<bool> closure_flags(const py::object& closed, size_t components) {
  if (py::isinstance<py::bool_>(closed)) return std::vector<bool>(components, closed.cast<bool>());
  auto flags = closed.cast<std::vector<bool>>();
  if (flags.size() != components)
    throw py::value_error("closed: expected one flag per component (" + std::to_string(components) + "), found " +
                          std::to_string(flags.size()));
  return flags;
}

geom::Link link_from_arrays(const py::object& points, const py::object& closed_flags, const py::object& open) {
  // open= is the other spelling: open=True (or one flag per component) is closed=False.
  py::object closed = closed_flags;
  if (!open.is_none()) {
    if (py::isinstance<py::bool_>(open)) {
      closed = py::bool_(!open.cast<bool>());
    } else {
      py::list flipped;
      for (const auto& flag : open) flipped.append(!flag.cast<bool>());
      closed = flipped;
    }
  }
  std::vector<Array> arrays;
  // One (N, 3) array is a knot; a sequence of them a link.
  if (py::isinstance<py::array>(points) && py::array(points.cast<py::array>()).ndim() == 2)
    arrays.push_back(points.cast<Array>());
  else
    for (const auto& item : points) arrays.push_back(py::reinterpret_borrow<py::object>(item).cast<Array>());
  const auto flags = closure_flags(closed, arrays.size());
  geom::Link link;
  for (size_t k = 0; k < arrays.size(); ++k) {
    const Array& a = arrays[k];
    if (a.ndim() != 2 || a.shape(1) != 3)
      throw py::value_error("component " + std::to_string(k) + ": expected an (N, 3) array of points");
    geom::Component c;
    c.closed = flags[k];
    c.vertices.resize(a.shape(0), 3);
    const auto view = a.unchecked<2>();
    for (py::ssize_t i = 0; i < a.shape(0); ++i)
      for (int d = 0; d < 3; ++d) c.vertices(i, d) = view(i, d);
    link.components.push_back(std::move(c));
  }
  geom::validate_link(link);  // std::invalid_argument: ValueError
  return link;
}

// The vertices of component k as an (N, 3) array sharing the link's memory (kept alive by it).
py::array points_view(py::object self, int k) {
  auto& link = self.cast<geom::Link&>();
  auto& v = link.components[static_cast<size_t>(k)].vertices;
  return py::array_t<double>({static_cast<py::ssize_t>(v.rows()), py::ssize_t{3}},
                             {static_cast<py::ssize_t>(3 * sizeof(double)), static_cast<py::ssize_t>(sizeof(double))},
                             v.data(), self);
}

std::optional<io::CurveFormat> format_of(const std::optional<std::string>& format) {
  if (!format) return std::nullopt;
  return io::parse_format(*format);
}

// measure's figures (as `taut measure --json`) with the struts and kinks as arrays.
py::dict measure(const geom::Link& link, double tau, bool smooth, bool rho_g_per_vertex) {
  thickness::ThicknessOptions options;
  options.tau = tau;
  options.rho_g_per_vertex = rho_g_per_vertex;
  options.validate();
  thickness::ThicknessReport r;
  std::optional<thickness::SmoothBoundReport> bound;
  {
    py::gil_scoped_release release;
    r = thickness::measure_thickness(link, options);
    if (smooth && !r.self_intersection) bound = thickness::smooth_ropelength_bound(link);
  }
  nlohmann::json j = report::measure_json(link, r, bound);
  py::dict out = to_python(j).cast<py::dict>();
  const auto m = static_cast<py::ssize_t>(r.struts.size()), n = static_cast<py::ssize_t>(r.kinks.size());
  py::array_t<int> strut_edges({m, py::ssize_t{4}}), kink_vertices({n, py::ssize_t{2}});
  py::array_t<double> strut_positions({m, py::ssize_t{2}}), strut_lengths(m), kink_minrads(n);
  py::array_t<int> kink_sides(n);
  auto se = strut_edges.mutable_unchecked<2>();
  auto sp = strut_positions.mutable_unchecked<2>();
  auto sl = strut_lengths.mutable_unchecked<1>();
  for (py::ssize_t i = 0; i < m; ++i) {
    const auto& s = r.struts[static_cast<size_t>(i)];
    se(i, 0) = s.comp_a, se(i, 1) = s.edge_a, se(i, 2) = s.comp_b, se(i, 3) = s.edge_b;
    sp(i, 0) = s.s, sp(i, 1) = s.t;
    sl(i) = s.distance;
  }
  auto kv = kink_vertices.mutable_unchecked<2>();
  auto km = kink_minrads.mutable_unchecked<1>();
  auto ks = kink_sides.mutable_unchecked<1>();
  for (py::ssize_t i = 0; i < n; ++i) {
    const auto& k = r.kinks[static_cast<size_t>(i)];
    kv(i, 0) = k.component, kv(i, 1) = k.vertex;
    km(i) = k.minrad;
    ks(i) = k.side;
  }
  out["strut_edges"] = strut_edges;
  out["strut_positions"] = strut_positions;
  out["strut_lengths"] = strut_lengths;
  out["kink_vertices"] = kink_vertices;
  out["kink_minrads"] = kink_minrads;
  out["kink_sides"] = kink_sides;
  if (rho_g_per_vertex) out["rho_g"] = to_python(nlohmann::json(r.rho_g));
  return out;
}

}  // namespace

void bind_link(py::module_& m) {
  py::class_<geom::Link>(m, "Link", "A polygonal knot or link: one (N, 3) array of vertices per component.")
      .def(py::init(&link_from_arrays), py::arg("points"), py::arg("closed") = true, py::arg("open") = py::none(),
           "From an (N, 3) array (a knot) or a sequence of them (a link); closed (or open): one flag or one per "
           "component. Raises ValueError for a component that is not a curve.")
      .def_property_readonly(
          "points",
          [](py::object self) {
            py::list out;
            for (int k = 0; k < self.cast<geom::Link&>().component_count(); ++k) out.append(points_view(self, k));
            return out;
          },
          "The vertices of each component, as arrays sharing the link's memory.")
      .def_property_readonly("closed",
                             [](const geom::Link& l) {
                               std::vector<bool> out;
                               for (const auto& c : l.components) out.push_back(c.closed);
                               return out;
                             })
      .def_property_readonly("component_count", &geom::Link::component_count)
      .def_property_readonly("vertex_count", &geom::Link::vertex_count)
      .def("length", &geom::Link::length, "The total length of the edges.")
      .def(
          "write",
          [](const geom::Link& l, const std::string& path, std::optional<std::string> format, bool overwrite) {
            const auto f = format_of(format);
            io::write_curve_file(path, l, f ? *f : io::format_from_path(path), overwrite);
          },
          py::arg("path"), py::arg("format") = py::none(), py::arg("overwrite") = false,
          "Writes a curve file (.vect, .tsv, .json, or format=); refuses to replace a file unless overwrite.")
      .def("measure", &measure, py::arg("tau") = 1.0, py::arg("smooth") = false, py::arg("rho_g_per_vertex") = false,
           "The figures of `taut measure --json` (a dict) with strut_edges, strut_positions, strut_lengths, "
           "kink_vertices, kink_minrads and kink_sides as arrays.")
      .def("__len__", &geom::Link::component_count)
      .def("__repr__", [](const geom::Link& l) {
        return "<taut.Link: " + std::to_string(l.component_count()) + " component" +
               (l.component_count() == 1 ? "" : "s") + ", " + std::to_string(l.vertex_count()) + " vertices>";
      });
  m.def(
      "read",
      [](const std::string& path, std::optional<std::string> format) {
        const auto f = format_of(format);
        return f ? io::read_curve_file(path, *f) : io::read_curve_file(path);
      },
      py::arg("path"), py::arg("format") = py::none(),
      "Reads a curve file (VECT, TSV/XYZ/CSV, JSON); ValueError with FILE:LINE for a bad one.");
  m.def(
      "make", [](const std::string& spec) { return catalog::curve_of_spec(spec); }, py::arg("spec"),
      "A curve from any curve argument of the CLI: 'trefoil', 'trefoil:200', 'torus:3,4', 'dt:4 6 2', "
      "'pd:[[...]]', a table name '7_4', 'L6a4' (needs the reference data) or a file.");
}

}  // namespace taut::python
