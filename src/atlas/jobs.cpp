#include "taut/atlas/jobs.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <stdexcept>

#include "taut/catalog/curve_spec.hpp"
#include "taut/io/csv_line.hpp"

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

std::vector<std::string> table_selection(const std::string& selection, const std::string& table_csv) {
  struct Part {
    int components = 0;  ///< 1 knots, 2 links (two or more components), 0 all
    int max_crossings = 1000;
  };
  std::vector<Part> parts;
  static const std::regex part(R"(^(knots|links|all)(?:(<=|<)(\d+))?$)");
  std::stringstream ss(selection);
  std::string text;
  while (std::getline(ss, text, ',')) {
    std::smatch m;
    if (!std::regex_match(text, m, part))
      throw std::invalid_argument("--table: expected knots, links or all, optionally <=N (e.g. knots<=10,links<=9), found '" +
                                  text + "'");
    Part p;
    p.components = m[1] == "knots" ? 1 : m[1] == "links" ? 2 : 0;
    if (m[2].matched) p.max_crossings = std::stoi(m[3]) - (m[2] == "<" ? 1 : 0);
    parts.push_back(p);
  }
  if (parts.empty()) throw std::invalid_argument("--table: expected knots, links or all, optionally <=N");
  std::ifstream in(table_csv);
  if (!in) throw std::invalid_argument(table_csv + ": cannot be read (set TAUT_SHARED to the shared folder)");
  std::string line;
  std::getline(in, line);
  const auto header = io::csv_fields(line);
  auto index = [&](const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) throw std::invalid_argument(table_csv + ":1: expected a column '" + name + "'");
    return static_cast<size_t>(it - header.begin());
  };
  const size_t type = index("type"), components = index("components"), crossings = index("crossings");
  std::vector<std::string> names;
  int number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    const auto f = io::csv_fields(line);
    int c = 0, x = 0;
    try {
      c = std::stoi(f.at(components));
      x = std::stoi(f.at(crossings));
    } catch (const std::exception&) {
      throw std::invalid_argument(table_csv + ":" + std::to_string(number) + ": expected whole numbers of components and crossings");
    }
    for (const Part& p : parts)
      if ((p.components == 0 || (p.components == 1) == (c == 1)) && x <= p.max_crossings) {
        names.push_back(f.at(type));
        break;
      }
  }
  return names;
}

}  // namespace taut::atlas
