// taut.tighten (the pipeline of `taut tighten`, in memory), taut.identify and the atlas database.

#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "taut/atlas/shipped.hpp"
#include "taut/atlas/store.hpp"
#include "taut/io/curve_file.hpp"
#include "taut/io/parse_error.hpp"
#include "taut/catalog/curve_spec.hpp"
#include "taut/report/figures_json.hpp"
#include "taut/tighten/pipeline.hpp"
#include "taut/tighten/run_directory.hpp"
#include "taut/tighten/vertex_constraints.hpp"
#include "taut/topology/identify.hpp"
#include "taut/topology/pd_code.hpp"
#include "taut/topology/type_check.hpp"

namespace taut::python {
namespace {

using tighten::PipelineOptions;

// The keyword options of taut.tighten: the pipeline's and the engine's, named as the CLI's flags
// (with underscores).
PipelineOptions pipeline_options(const py::kwargs& kw) {
  PipelineOptions o;
  using Setter = std::function<void(py::handle)>;
  auto& t = o.tighten;
  const std::map<std::string, Setter> setters = {
      {"method",
       [&](py::handle v) {
         const auto m = v.cast<std::string>();
         if (m == "gradient") o.method = tighten::Method::gradient;
         else if (m == "newton") o.method = tighten::Method::newton;
         else if (m != "auto") throw py::value_error("method: expected 'auto', 'gradient' or 'newton', found '" + m + "'");
       }},
      {"coarsen",
       [&](py::handle v) {
         if (py::isinstance<py::str>(v) && v.cast<std::string>() == "auto") return;
         o.coarsen = v.cast<int>();
       }},
      {"resolution", [&](py::handle v) { if (!v.is_none()) o.resolution = v.cast<double>(); }},
      {"relax",  // None or "auto": where the start is rough
       [&](py::handle v) {
         if (v.is_none() || (py::isinstance<py::str>(v) && v.cast<std::string>() == "auto")) return;
         o.relax = v.cast<bool>();
       }},
      {"refine", [&](py::handle v) { o.refine = v.cast<std::vector<double>>(); }},
      {"stage_time_limit", [&](py::handle v) { o.stage_time_limit = v.cast<double>(); }},
      {"tau", [&](py::handle v) { t.tau = v.cast<double>(); }},
      {"stop_residual", [&](py::handle v) { t.stop_residual = v.cast<double>(); }},
      {"plateau_window", [&](py::handle v) { t.plateau_window = v.cast<long>(); }},
      {"plateau_tolerance", [&](py::handle v) { t.plateau_tolerance = v.cast<double>(); }},
      {"max_steps", [&](py::handle v) { t.max_steps = v.cast<long>(); }},
      {"time_limit", [&](py::handle v) { t.time_limit = v.cast<double>(); }},
      {"kink_tolerance", [&](py::handle v) { t.kink_tolerance = v.cast<double>(); }},
      {"max_step", [&](py::handle v) { t.max_step = v.cast<double>(); }},
      {"min_step", [&](py::handle v) { t.min_step = v.cast<double>(); }},
      {"equilateral", [&](py::handle v) { t.equilateral = v.cast<double>(); }},
      {"nonmonotone", [&](py::handle v) { t.nonmonotone_memory = v.cast<int>(); }},
  };
  for (const auto& [key, value] : kw) {
    const auto name = key.cast<std::string>();
    const auto it = setters.find(name);
    if (it == setters.end()) throw py::type_error("tighten() got an unknown option '" + name + "'");
    it->second(value);
  }
  try {
    o.validate();
  } catch (const std::invalid_argument& e) {
    throw py::value_error(e.what());
  }
  return o;
}

// The per-step log of a run, as columns.
struct StepLog {
  std::vector<int> stage;
  std::vector<long> step;
  std::vector<double> ropelength, residual, thickness, length, cpu_seconds, step_size;
  std::vector<int> struts, kinks;

  void add(const tighten::TightenProgress& p, int s) {
    stage.push_back(s);
    step.push_back(p.step);
    ropelength.push_back(p.ropelength);
    residual.push_back(p.residual);
    thickness.push_back(p.thickness);
    length.push_back(p.length);
    cpu_seconds.push_back(p.cpu_seconds);
    step_size.push_back(p.step_size);
    struts.push_back(p.struts);
    kinks.push_back(p.kinks);
  }
  py::dict columns() const {
    py::dict d;
    d["stage"] = py::array_t<int>(static_cast<py::ssize_t>(stage.size()), stage.data());
    d["step"] = py::array_t<long>(static_cast<py::ssize_t>(step.size()), step.data());
    for (const auto& [name, v] : std::vector<std::pair<const char*, const std::vector<double>*>>{
             {"ropelength", &ropelength}, {"residual", &residual}, {"thickness", &thickness},
             {"length", &length}, {"cpu_seconds", &cpu_seconds}, {"step_size", &step_size}})
      d[name] = py::array_t<double>(static_cast<py::ssize_t>(v->size()), v->data());
    d["struts"] = py::array_t<int>(static_cast<py::ssize_t>(struts.size()), struts.data());
    d["kinks"] = py::array_t<int>(static_cast<py::ssize_t>(kinks.size()), kinks.data());
    return d;
  }
};

// The dict a progress callable receives after every accepted step.
py::dict step_info(const tighten::TightenProgress& p, int stage) {
  py::dict d;
  d["stage"] = stage;
  d["step"] = p.step;
  d["ropelength"] = p.ropelength;
  d["residual"] = p.residual;
  d["thickness"] = p.thickness;
  d["struts"] = p.struts;
  d["kinks"] = p.kinks;
  d["cpu_seconds"] = p.cpu_seconds;
  return d;
}

// The pipeline of `taut tighten` on a link, without files: the plan, every start and stage, the
// best kept. The GIL is released while it runs and taken for each step's progress call and
// signal check, so Ctrl-C stops the run (KeyboardInterrupt) between steps.
py::tuple run_tighten(const geom::Link& input, const py::object& progress, const py::kwargs& kw) {
  const PipelineOptions options = pipeline_options(kw);
  StepLog log;
  Interruptions interruptions;
  tighten::PipelineState state;
  tighten::PipelineResult result;
  {
    py::gil_scoped_release release;
    const auto type = topology::identify_quietly(input);
    state = tighten::begin_pipeline(input, options, type);
    state.input_name = "python";
    const auto callback = [&](const tighten::TightenProgress& p, int stage) {
      log.add(p, stage);
      return interruptions.keep_going([&] {
        if (progress.is_none()) return true;
        const py::object go_on = progress(step_info(p, stage));
        return go_on.is_none() || go_on.cast<bool>();
      });
    };
    result = tighten::run_pipeline(state, callback);
  }
  interruptions.rethrow();  // KeyboardInterrupt, or what the callable raised
  nlohmann::json summary = tighten::summary_json(state, result);
  geom::Link final_link = state.link;
  tighten::scale_link(final_link, tighten::kOutputRadius);  // as final.vect: tube radius 1/2
  // The log's arrays are made when asked for: importing numpy costs 0.1 CPU s, 5 % of trefoil150.
  return py::make_tuple(py::cast(std::move(final_link)), to_python(summary), py::cast(std::move(log)));
}

py::object identify_any(const py::object& what, int directions) {
  topology::IdentifyOptions options;
  options.directions = directions;
  options.max_directions = std::max(options.max_directions, directions);
  topology::Identification id;
  if (py::isinstance<py::str>(what)) {
    const auto spec = what.cast<std::string>();
    py::gil_scoped_release release;
    if (const auto code = catalog::diagram_of_spec(spec))
      id = topology::identify(topology::diagram_from_pd(*code, spec), options);
    else
      id = topology::identify(catalog::curve_of_spec(spec), options);
  } else {
    const auto& link = what.cast<const geom::Link&>();
    py::gil_scoped_release release;
    id = topology::identify(link, options);
  }
  return to_python(report::identification_json(id));
}

// A row as a dict (the database's columns; a shipped row has no rundir or error).
py::dict row_dict(const atlas::Row& r) {
  py::dict d;
  d["input"] = r.input;
  d["name"] = r.name;
  d["settings"] = r.settings;
  d["type"] = r.knot_type;
  d["components"] = r.components;
  d["vertices"] = r.vertices;
  d["ropelength"] = r.ropelength;
  d["smooth_ropelength"] = r.smooth_ropelength;
  d["residual"] = r.residual;
  d["steps"] = r.steps;
  d["cpu_seconds"] = r.cpu_seconds;
  d["termination"] = r.termination;
  d["type_preserved"] = r.type_preserved;
  d["rundir"] = r.rundir;
  d["error"] = r.error;
  d["machine"] = r.machine;
  d["finished_at"] = r.finished_at;
  return d;
}

py::list atlas_rows(const std::string& db) {
  if (!std::filesystem::exists(db)) throw py::value_error(db + ": no such atlas database");
  const atlas::Store store(db);
  py::list out;
  for (const auto& r : store.rows()) out.append(row_dict(r));
  return out;
}

// A shipped atlas folder (data/atlas): its rows with their curves.
py::list shipped_atlas(const std::string& dir) {
  std::vector<atlas::ShippedRow> rows;
  try {
    rows = atlas::read_shipped(dir);
  } catch (const io::ParseError& e) {
    throw py::value_error(e.what());
  }
  py::list out;
  for (const auto& r : rows) {
    py::dict d = row_dict(atlas::row_of_shipped(r));
    d["struts"] = r.struts;
    d["kinks"] = r.kinks;
    d["command"] = r.command;
    try {
      d["link"] = io::read_curve_file((std::filesystem::path(dir) / r.curve).string());
    } catch (const io::ParseError& e) {
      throw py::value_error(e.what());
    }
    out.append(d);
  }
  return out;
}

}  // namespace

void bind_runs(py::module_& m) {
  py::class_<StepLog>(m, "_StepLog").def("columns", &StepLog::columns, "The per-step log as numpy arrays.");
  m.def("_tighten", &run_tighten, py::arg("link"), py::arg("progress") = py::none(),
        "The tightening pipeline (see taut.tighten): (final link, summary dict, step log columns).");
  m.def("identify", &identify_any, py::arg("what"), py::arg("directions") = 6,
        "The knot or link type of a Link or of a curve argument ('pd:...', 'dt:...', '7_4', a file): "
        "the fields of `taut identify --json`.");
  m.def("atlas_rows", &atlas_rows, py::arg("db"), "The rows of a `taut atlas` database, as dicts.");
  m.def("shipped_atlas", &shipped_atlas, py::arg("dir"),
        "The rows of a shipped atlas folder (the repository's data/atlas, or one `taut atlas --export` wrote), "
        "as dicts with their curves as Link ('link', at thickness 1/2).");
}

}  // namespace taut::python
