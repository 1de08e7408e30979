#include "taut/atlas/jobs.hpp"

#include <algorithm>
#include <filesystem>
#include <set>
#include <stdexcept>

#include "taut/catalog/curve_spec.hpp"

namespace taut::atlas {
namespace {

namespace fs = std::filesystem;

bool is_curve_file(const fs::path& p) {
  static const std::set<std::string> kExtensions = {".vect", ".tsv", ".xyz", ".txt", ".json"};
  return fs::is_regular_file(p) && kExtensions.count(p.extension().string()) > 0;
}

}  // namespace

bool is_catalog_name(const std::string& input) {
  return catalog::is_curve_name(input) && !fs::exists(input);  // an existing file wins, as everywhere
}

std::vector<Job> expand_inputs(const std::vector<std::string>& inputs) {
  std::vector<Job> jobs;
  std::set<std::string> seen_inputs, names;
  auto add = [&](const std::string& input, std::string name) {
    if (!seen_inputs.insert(input).second) return;
    for (const char c : std::string("/ \\")) std::replace(name.begin(), name.end(), c, '_');
    std::string unique = name;
    for (int k = 2; names.count(unique); ++k) unique = name + "-" + std::to_string(k);
    names.insert(unique);
    jobs.push_back({input, unique});
  };
  for (const std::string& input : inputs) {
    if (is_catalog_name(input)) {
      std::string name = input;
      std::replace(name.begin(), name.end(), ':', '_');
      std::replace(name.begin(), name.end(), ',', '-');
      for (const char c : std::string("[] ")) name.erase(std::remove(name.begin(), name.end(), c), name.end());
      add(input, name);
      continue;
    }
    const fs::path p(input);
    if (fs::is_directory(p)) {
      std::vector<fs::path> files;
      for (const auto& e : fs::directory_iterator(p))
        if (is_curve_file(e.path())) files.push_back(e.path());
      std::sort(files.begin(), files.end());
      for (const auto& f : files) add(f.string(), f.stem().string());
    } else if (fs::exists(p)) {
      add(p.string(), p.stem().string());
    } else {
      throw std::invalid_argument(
          input + ": no such file or folder (nor a curve name like builtin:trefoil, torus:2,5, dt:4 6 2 or 7_4)");
    }
  }
  return jobs;
}

}  // namespace taut::atlas
