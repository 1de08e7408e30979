#pragma once
// `taut atlas --mpi` under mpirun: rank 0 is the coordinator and the only one that opens the
// database; ranks 1.. ask it for jobs, run them and send back their rows (as JSON), so the
// database needs no shared filesystem (the inputs and run directories are read and written by
// the workers where they run).

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "taut/atlas/jobs.hpp"
#include "taut/atlas/store.hpp"

namespace taut::cli {

/// A row as JSON and back (between ranks, and from the process that ran it).
inline nlohmann::json row_to_json(const atlas::Row& r) {
  return {{"input", r.input},
          {"name", r.name},
          {"settings", r.settings},
          {"knot_type", r.knot_type},
          {"components", r.components},
          {"vertices", r.vertices},
          {"ropelength", r.ropelength},
          {"smooth_ropelength", r.smooth_ropelength},
          {"residual", r.residual},
          {"steps", r.steps},
          {"cpu_seconds", r.cpu_seconds},
          {"termination", r.termination},
          {"type_preserved", r.type_preserved},
          {"rundir", r.rundir},
          {"error", r.error},
          {"machine", r.machine}};
}

inline atlas::Row row_from_json(const nlohmann::json& j) {
  atlas::Row r;
  r.input = j["input"];
  r.name = j["name"];
  r.settings = j["settings"];
  r.knot_type = j["knot_type"];
  r.components = j["components"];
  r.vertices = j["vertices"];
  r.ropelength = j["ropelength"];
  r.smooth_ropelength = j["smooth_ropelength"];
  r.residual = j["residual"];
  r.steps = j["steps"];
  r.cpu_seconds = j["cpu_seconds"];
  r.termination = j["termination"];
  r.type_preserved = j["type_preserved"];
  r.rundir = j["rundir"];
  r.error = j["error"];
  r.machine = j.value("machine", "");
  return r;
}

/// Returns the exit code of this rank (kExitBadInput when MPI is missing or there are < 2 ranks).
int run_atlas_mpi(const std::string& db, const std::vector<std::string>& inputs,
                  const std::string& settings,
                  const std::function<atlas::Row(const atlas::Job&)>& runner,
                  const std::function<std::string(const atlas::Row&)>& describe);

}  // namespace taut::cli
