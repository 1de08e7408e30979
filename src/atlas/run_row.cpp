#include "taut/atlas/run_row.hpp"

#include <fmt/format.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>

#include "taut/atlas/starts.hpp"
#include "taut/catalog/curve_spec.hpp"
#include "taut/io/curve_file.hpp"
#include "taut/io/parse_error.hpp"
#include "taut/thickness/smooth_bound.hpp"
#include "taut/tighten/run_directory.hpp"
#include "taut/topology/identify.hpp"

namespace taut::atlas {

namespace fs = std::filesystem;

std::string run_folder_name(const std::string& name, const std::string& settings_key) {
  std::uint64_t h = 14695981039346656037ull;
  for (const unsigned char c : settings_key) h = (h ^ c) * 1099511628211ull;
  return fmt::format("{}.{:08x}", name, static_cast<std::uint32_t>(h ^ (h >> 32)));
}

Row run_row(const Job& job, const RunSettings& settings, const std::string& runs_dir,
            const std::function<bool()>& keep_going) {
  Row row;
  row.input = job.input;
  row.name = job.name;
  row.settings = settings.key();
  row.machine = machine_description();
  const fs::path runs(runs_dir);
  const std::string key = run_folder_name(job.name, row.settings);
  const fs::path rundir = runs / key, start = runs / (key + ".start.vect");
  row.rundir = rundir.string();
  auto failed = [&](const std::string& why) {
    row.termination = "failed";
    row.error = why;
    return row;
  };
  // An input that is not a curve (a bad file, an unknown name) is refused, not failed.
  auto refused = [&](const std::string& why) {
    failed(why);
    row.termination = "refused";
    return row;
  };
  geom::Link raw;
  try {
    raw = catalog::curve_of_spec(job.input);
  } catch (const io::ParseError& e) {
    return refused(e.what());
  } catch (const std::exception& e) {
    return refused(job.input + ": " + e.what());
  }
  std::optional<topology::Identification> type;
  try {
    type = topology::identify(raw);
    row.knot_type = topology::describe(*type);
  } catch (const std::exception&) {
  }
  geom::Link curve = raw;
  try {
    curve = atlas_start(raw);
  } catch (const std::exception& e) {  // a stick polygon that meets itself
    return refused(job.input + ": " + e.what());
  }
  try {
    fs::create_directories(runs);
    io::write_curve_file(start.string(), curve, io::CurveFormat::vect, true);
  } catch (const std::exception& e) {
    return failed(start.string() + ": " + e.what());
  }
  tighten::RunRequest request;
  request.input_name = start.string();
  request.input = curve;
  request.options = settings.pipeline_options();
  request.dir = rundir.string();
  request.resume = fs::exists(rundir / "checkpoint.json");
  const auto go_on = [&](const tighten::TightenProgress&, int) { return !keep_going || keep_going(); };
  try {
    try {
      tighten::tighten_in_directory(request, go_on);
    } catch (const std::invalid_argument&) {
      if (!request.resume) throw;
      request.resume = false;  // a checkpoint of an older taut, or unreadable: the run starts again
      tighten::tighten_in_directory(request, go_on);
    }
  } catch (const std::exception& e) {
    return failed(start.string() + ": " + e.what());
  }
  try {
    const auto summary = nlohmann::json::parse(std::ifstream(rundir / "summary.json"));
    const geom::Link final_curve = io::read_curve_file((rundir / "final.vect").string());
    row.components = final_curve.component_count();
    row.vertices = final_curve.vertex_count();
    row.ropelength = summary.at("ropelength").get<double>();
    row.residual = summary.at("residual").get<double>();
    row.steps = summary.at("steps").get<long>();
    row.cpu_seconds = summary.at("cpu_seconds").get<double>();
    row.termination = summary.at("termination").get<std::string>();
    row.smooth_ropelength = thickness::smooth_ropelength_bound(final_curve).ropelength;
    if (type) row.type_preserved = topology::same_type(*type, topology::identify(final_curve));
  } catch (const std::exception& e) {
    return failed((rundir / "summary.json").string() + ": " + e.what());
  }
  return row;
}

}  // namespace taut::atlas
