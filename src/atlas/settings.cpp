#include "taut/atlas/settings.hpp"

#include <fmt/format.h>
#include <sys/utsname.h>

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace taut::atlas {
namespace {

// The version of the atlas's strategy (its starts and pipeline) in every key: rows made by another
// strategy are not taken for this one's.
constexpr const char* kStrategy = "sticks=redrawn:3/32;pipeline=auto-3";

std::string refine_list(const std::vector<double>& refine) {
  std::string list;
  for (double r : refine) {
    if (!list.empty()) list += ',';
    list += fmt::format("{:g}", r);
  }
  return list;
}

std::vector<double> parse_refine(const std::string& list) {
  std::vector<double> out;
  std::stringstream in(list);
  for (std::string part; std::getline(in, part, ',');) out.push_back(std::stod(part));
  return out;
}

}  // namespace

void RunSettings::validate() const {
  for (double r : refine)
    if (!(r >= 0)) throw std::invalid_argument("RunSettings.refine: expected values >= 0");
  if (!(stop_residual > 0)) throw std::invalid_argument("RunSettings.stop_residual: expected > 0");
  if (!(time_limit >= 0)) throw std::invalid_argument("RunSettings.time_limit: expected >= 0");
  if (!(stage_time_limit >= 0)) throw std::invalid_argument("RunSettings.stage_time_limit: expected >= 0");
  if (max_steps < 0) throw std::invalid_argument("RunSettings.max_steps: expected >= 0");
  if (coarsen < 0) throw std::invalid_argument("RunSettings.coarsen: expected >= 0");
  if (relax != "auto" && relax != "yes" && relax != "no")
    throw std::invalid_argument("RunSettings.relax: expected auto, yes or no");
}

std::string RunSettings::key() const {
  std::string key = fmt::format("refine={};stop_residual={:g};time_limit={:g};max_steps={};{}",
                                refine_list(refine), stop_residual, time_limit, max_steps, kStrategy);
  if (stage_time_limit > 0) key += fmt::format(";stage_time_limit={:g}", stage_time_limit);
  if (coarsen > 0) key += fmt::format(";coarsen={}", coarsen);
  if (resolution >= 0) key += fmt::format(";resolution={:g}", resolution);
  if (relax != "auto") key += ";relax=" + relax;
  return key;
}

RunSettings RunSettings::from_key(const std::string& key) {
  RunSettings s;
  std::string strategy;
  std::stringstream in(key);
  try {
    for (std::string part; std::getline(in, part, ';');) {
      const auto eq = part.find('=');
      if (eq == std::string::npos) throw std::invalid_argument("expected NAME=VALUE, found '" + part + "'");
      const std::string name = part.substr(0, eq), value = part.substr(eq + 1);
      if (name == "refine") s.refine = parse_refine(value);
      else if (name == "stop_residual") s.stop_residual = std::stod(value);
      else if (name == "time_limit") s.time_limit = std::stod(value);
      else if (name == "max_steps") s.max_steps = std::stol(value);
      else if (name == "stage_time_limit") s.stage_time_limit = std::stod(value);
      else if (name == "coarsen") s.coarsen = std::stoi(value);
      else if (name == "resolution") s.resolution = std::stod(value);
      else if (name == "relax") s.relax = value;
      else if (name == "sticks" || name == "pipeline") strategy += (strategy.empty() ? "" : ";") + part;
      else throw std::invalid_argument("unknown setting '" + name + "'");
    }
  } catch (const std::logic_error& e) {  // stod's invalid_argument and out_of_range too
    throw std::invalid_argument("atlas settings '" + key + "': " + e.what());
  }
  if (strategy != kStrategy)
    throw std::invalid_argument("atlas settings '" + key + "': made by another strategy than this taut's (" +
                                kStrategy + ")");
  s.validate();
  return s;
}

std::vector<std::string> RunSettings::arguments() const {
  std::vector<std::string> args;
  if (!refine.empty()) args.insert(args.end(), {"--refine", refine_list(refine)});
  args.insert(args.end(), {"--stop-residual", fmt::format("{:g}", stop_residual), "--time-limit-per-run",
                           fmt::format("{:g}", time_limit), "--max-steps-per-run", std::to_string(max_steps)});
  if (stage_time_limit > 0) args.insert(args.end(), {"--stage-time-limit", fmt::format("{:g}", stage_time_limit)});
  if (coarsen > 0) args.insert(args.end(), {"--coarsen", std::to_string(coarsen)});
  if (resolution >= 0) args.insert(args.end(), {"--resolution", fmt::format("{:g}", resolution)});
  args.insert(args.end(), {"--relax", relax});
  return args;
}

tighten::PipelineOptions RunSettings::pipeline_options() const {
  tighten::PipelineOptions o;
  o.tighten.stop_residual = stop_residual;
  o.tighten.time_limit = time_limit;
  if (max_steps > 0) o.tighten.max_steps = max_steps;
  o.refine = refine;
  o.stage_time_limit = stage_time_limit;
  if (coarsen > 0) o.coarsen = coarsen;
  if (resolution >= 0) o.resolution = resolution;
  if (relax != "auto") o.relax = relax == "yes";
  return o;
}

std::string command_of(const std::string& input, const RunSettings& settings) {
  // Names hold '^' and '<', which shells read: quoted.
  std::string command = "taut atlas '" + input + "' --db atlas.sqlite";
  for (const auto& a : settings.arguments()) command += " " + a;
  return command;
}

std::string machine_description() {
  std::string model;
  std::ifstream cpuinfo("/proc/cpuinfo");
  for (std::string line; model.empty() && std::getline(cpuinfo, line);)
    if (line.rfind("model name", 0) == 0 && line.find(':') != std::string::npos) {
      model = line.substr(line.find(':') + 1);
      model.erase(0, model.find_first_not_of(' '));
    }
  utsname un{};
  const std::string os = uname(&un) == 0 ? fmt::format("{} {} {}", un.sysname, un.release, un.machine) : "";
  return fmt::format("{}, {} cores, {}", model.empty() ? "unknown CPU" : model,
                     std::thread::hardware_concurrency(), os);
}

}  // namespace taut::atlas
