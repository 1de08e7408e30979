// taut.mesh (tube meshes), taut.adsorb (Walker's scenes) and taut.inflate (knot inflation).

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <atomic>
#include <optional>
#include <string>

#include "bindings.hpp"
#include "taut/fem/p2_curve.hpp"
#include "taut/geom/tube.hpp"
#include "taut/relax/relax.hpp"
#include "taut/sqp/adsorb.hpp"
#include "taut/sqp/inflate.hpp"
#include "taut/sqp/scenes.hpp"

namespace taut::python {
namespace {

// A P2 curve as the caller sees it: its nodes (an (N, 3) array) and the polygon through 4
// samples per element (a Link).
void add_curve(py::dict& out, const fem::P2Curve& curve) {
  const auto n = static_cast<py::ssize_t>(curve.node_count());
  py::array_t<double> nodes({n, py::ssize_t{3}});
  auto v = nodes.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < n; ++i)
    for (int d = 0; d < 3; ++d) v(i, d) = curve.x(3 * i + d);
  out["nodes"] = nodes;
  geom::Link link;
  link.components.push_back(fem::sample(curve, 4));
  out["link"] = py::cast(std::move(link));
}

py::dict mesh(const geom::Link& link, double radius, int sides) {
  geom::TubeOptions o;
  o.radius = radius;
  o.sides = sides;
  o.validate();
  const geom::TriangleMesh m = geom::tube_mesh(link, o);
  const auto nv = static_cast<py::ssize_t>(m.vertices.size()), nt = static_cast<py::ssize_t>(m.triangles.size());
  py::array_t<double> vertices({nv, py::ssize_t{3}});
  py::array_t<int> triangles({nt, py::ssize_t{3}});
  auto v = vertices.mutable_unchecked<2>();
  auto t = triangles.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < nv; ++i)
    for (int d = 0; d < 3; ++d) v(i, d) = m.vertices[static_cast<size_t>(i)][d];
  for (py::ssize_t i = 0; i < nt; ++i)
    for (int d = 0; d < 3; ++d) t(i, d) = m.triangles[static_cast<size_t>(i)][static_cast<size_t>(d)];
  py::dict out;
  out["vertices"] = vertices;
  out["triangles"] = triangles;
  out["volume"] = geom::enclosed_volume(m);
  return out;
}

py::dict adsorb_scene(const std::string& name, int elements, std::optional<int> max_iterations) {
  sqp::AdsorbScene scene = sqp::adsorb_scene(name, elements);
  if (max_iterations) scene.options.max_iterations = *max_iterations;
  Interruptions watch;
  sqp::AdsorbSummary s;
  {
    py::gil_scoped_release release;
    s = sqp::adsorb(scene.curve, *scene.surface, scene.options,
                    [&](const sqp::AdsorbIteration&) { return watch.keep_going(); });
  }
  watch.rethrow();
  py::dict out;
  out["scene"] = name;
  out["termination"] = sqp::termination_name(s.termination);
  out["iterations_step1"] = s.iterations_step1;
  out["iterations_step2"] = s.iterations_step2;
  out["bending_energy"] = s.bending_energy;
  out["proximity_energy"] = s.proximity_energy;
  out["B_inf"] = s.b_inf;
  out["C_inf"] = s.c_inf;
  out["min_self_distance"] = s.min_self_distance;
  out["paper"] = py::dict(py::arg("length") = scene.paper_length, py::arg("iterations_step1") = scene.paper_iterations_step1,
                          py::arg("iterations_step2") = scene.paper_iterations_step2,
                          py::arg("B_inf") = scene.paper_b_inf, py::arg("C_inf") = scene.paper_c_inf);
  add_curve(out, scene.curve);
  return out;
}

py::dict inflate_knot(const py::object& knot, int elements, int max_outer) {
  fem::P2Curve curve;
  if (py::isinstance<py::str>(knot)) {
    if (knot.cast<std::string>() != "trefoil") throw py::value_error("inflate: 'trefoil' (Walker's (82)) or a Link");
    curve = sqp::walker_trefoil(elements);
  } else {
    const auto& link = knot.cast<const geom::Link&>();
    if (link.component_count() != 1 || !link.components[0].closed)
      throw py::value_error("inflate: expected one closed component (a knot)");
    curve = fem::from_spline(link.components[0], elements);
  }
  sqp::InflateOptions o;
  o.max_outer_iterations = max_outer;
  Interruptions watch;
  sqp::InflateSummary s;
  {
    py::gil_scoped_release release;
    s = sqp::inflate(curve, o, [&](const sqp::InflateIteration&) { return watch.keep_going(); });
  }
  watch.rethrow();
  py::dict out;
  out["termination"] = sqp::termination_name(s.termination);
  out["ropelength_initial"] = s.ropelength_initial;
  out["ropelength"] = s.ropelength_final;
  out["rho_g_min"] = s.rho_g_min;
  out["rho_g_spread"] = s.rho_g_spread;
  out["length"] = s.length;
  out["outer_iterations"] = s.outer_iterations;
  out["inner_iterations"] = s.inner_iterations;
  out["f"] = py::array_t<double>(s.f.size(), s.f.data());
  out["rho_g"] = py::array_t<double>(s.rho_g.size(), s.rho_g.data());
  add_curve(out, curve);
  return out;
}

py::tuple relax_link(const geom::Link& input, int steps, int vertices, const std::string& metric, bool edge_lengths,
                     double tolerance, double alpha, double beta) {
  relax::RelaxOptions o;
  o.vertices = vertices;
  o.flow.max_steps = steps;
  o.flow.tolerance = tolerance;
  o.flow.edge_lengths = edge_lengths;
  o.flow.energy.alpha = alpha;
  o.flow.energy.beta = beta;
  if (metric == "l2") o.flow.metric = relax::Metric::l2;
  else if (metric != "sobolev") throw py::value_error("metric: expected 'sobolev' or 'l2', found '" + metric + "'");
  geom::Link link = input;
  Interruptions watch;
  relax::RelaxSummary s;
  {
    py::gil_scoped_release release;
    s = relax::relax_curve(link, o, [&](int, int, double, const geom::Link&) { return watch.keep_going(); });
  }
  watch.rethrow();
  py::dict summary;
  summary["termination"] = relax::termination_name(s.flow.termination);
  summary["steps"] = s.steps;
  summary["criticality"] = s.flow.criticality;
  summary["gap_steps"] = s.gap_phase.steps;
  summary["refused_trials"] = s.gap_phase.refused_trials + s.flow.refused_trials;
  summary["energy_initial"] = s.energy_initial;
  summary["energy"] = s.energy;
  summary["ropelength_initial"] = s.ropelength_initial;
  summary["ropelength"] = s.ropelength;
  summary["vertices"] = s.vertices;
  return py::make_tuple(py::cast(std::move(link)), summary);
}

}  // namespace

void bind_fem(py::module_& m) {
  const relax::RelaxOptions d;
  m.def("relax", &relax_link, py::arg("link"), py::arg("steps") = d.flow.max_steps, py::arg("vertices") = 0,
        py::arg("metric") = "sobolev", py::arg("edge_lengths") = true, py::arg("tolerance") = d.flow.tolerance,
        py::arg("alpha") = d.flow.energy.alpha, py::arg("beta") = d.flow.energy.beta,
        "Relaxes a start curve as taut relax does (docs/relax.md): (the relaxed link, a summary dict). The "
        "input is not changed.");
  m.def("mesh", &mesh, py::arg("link"), py::arg("radius") = 0.5, py::arg("sides") = 16,
        "The tube around a link as a closed triangle mesh: vertices (V, 3), triangles (T, 3), volume.");
  m.def("adsorb", &adsorb_scene, py::kw_only(), py::arg("scene"), py::arg("elements") = 0,
        py::arg("max_iterations") = py::none(),
        "One of Walker's adsorption scenes (sphere-coil, tennis-ball, rounded-cube, equipotential, genus2): "
        "its summary, the paper's figures, the final P2 nodes and a Link through 4 samples per element.");
  m.def("inflate", &inflate_knot, py::arg("knot") = "trefoil", py::arg("elements") = 200, py::arg("max_outer") = 1000,
        "Knot inflation (Walker's Algorithm 3) of 'trefoil' (eq. 82) or a closed Link: summary, f and rho_G per "
        "node, the final nodes and a Link.");
}

}  // namespace taut::python
