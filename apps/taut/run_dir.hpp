#pragma once
// What the run commands (tighten, adsorb, inflate) share: the run-directory rule and the P2
// curve file of final.json.

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "taut/fem/p2_curve.hpp"

namespace taut::cli {

/// A run directory must be new or empty; when reuse_ours (--force, --resume) it may hold files
/// the command writes (`outputs`, and their temporaries NAME.tmp-taut that a kill during a write
/// leaves), and nothing else. Returns the problem, or "".
inline std::string check_run_directory(const std::string& dir, const std::vector<std::string>& outputs,
                                       bool reuse_ours, const std::string& not_empty_hint) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(dir, ec)) return "";
  if (!fs::is_directory(dir, ec)) return dir + ": exists and is not a directory";
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (!reuse_ours) return dir + ": not empty (" + not_empty_hint + ")";
    // A run killed while writing leaves a temporary file of ours (io::write_file_atomically's).
    const std::string suffix = ".tmp-taut";
    const bool ours_temporary = name.size() > suffix.size() && name.ends_with(suffix) &&
                                std::find(outputs.begin(), outputs.end(), name.substr(0, name.size() - suffix.size())) !=
                                    outputs.end();
    if (!ours_temporary && std::find(outputs.begin(), outputs.end(), name) == outputs.end())
      return dir + ": holds " + name + ", which taut did not write; refusing to use it";
  }
  return "";
}

/// Checks, before the work, that the run directory can be made and written into: a folder that
/// cannot fails now, not after the run. What it makes for the check it takes away again (a later
/// refusal of the input leaves nothing behind). Returns the problem, or "".
inline std::string check_run_directory_writable(const std::string& dir, const std::string& output) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::path top;  // the outermost folder this check makes
  for (fs::path p = fs::absolute(dir, ec); !p.empty() && !fs::exists(p, ec); p = p.parent_path()) {
    top = p;
    if (p == p.parent_path()) break;
  }
  std::string problem;
  if (fs::create_directories(dir, ec); ec) {
    problem = dir + ": cannot create the run directory (" + ec.message() + ")";
  } else {
    const fs::path probe = fs::path(dir) / (output + ".tmp-taut");  // a name of ours (see above)
    std::FILE* f = std::fopen(probe.c_str(), "wb");
    if (!f || std::fputs("probe\n", f) < 0) problem = dir + ": cannot write into the run directory";
    if (f) std::fclose(f);
    fs::remove(probe, ec);
  }
  if (!top.empty()) fs::remove_all(top, ec);  // it did not exist: everything in it is this check's
  return problem;
}

/// final.json of a P2 curve (docs/file-formats.md); `extra` fields are added.
inline nlohmann::json p2_curve_json(const fem::P2Curve& c, nlohmann::json extra = nlohmann::json::object()) {
  nlohmann::json nodes = nlohmann::json::array();
  for (int i = 0; i < c.node_count(); ++i) nodes.push_back({c.node(i).x(), c.node(i).y(), c.node(i).z()});
  extra["format"] = "taut-p2-curve";
  extra["closed"] = c.closed;
  extra["elements"] = c.element_count();
  extra["nodes"] = nodes;
  return extra;
}

}  // namespace taut::cli
