#pragma once
// What the run commands (tighten, adsorb, inflate) share: the run-directory rule and the P2
// curve file of final.json.

#include <algorithm>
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
