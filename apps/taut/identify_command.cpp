// `taut identify INPUT`: what knot or link a curve or a PD code is; `taut identify-table`:
// regenerate the invariant table from the reference data. Parsing and printing only.

#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <vector>
#include <nlohmann/json.hpp>
#include <sstream>

#include "commands.hpp"
#include "curve_input.hpp"
#include "taut/catalog/curve_spec.hpp"
#include "taut/io/curve_file.hpp"
#include "taut/io/parse_error.hpp"
#include "taut/report/figures_json.hpp"
#include "taut/topology/identify.hpp"
#include "taut/topology/pd_code.hpp"
#include "taut/topology/table_build.hpp"

namespace taut::cli {
namespace {

struct IdentifyArgs {
  std::vector<std::string> inputs;
  std::string format;
  bool json = false;
  topology::IdentifyOptions options;
};

// A diagram (pd:, dt:, a table name, a file holding a PD code) is identified as it is; a curve is
// projected first.
topology::Identification identify_input(const IdentifyArgs& a, const std::string& input) {
  using namespace topology;
  if (const auto code = catalog::diagram_of_spec(input, {a.format, ""}))
    return identify(diagram_from_pd(*code, input), a.options);
  return identify(load_curve(input, a.format), a.options);
}

// The identification, or the error on stderr and the exit code it means.
std::optional<topology::Identification> identify_or_report(const IdentifyArgs& a, const std::string& input,
                                                           int& code) {
  try {
    return identify_input(a, input);
  } catch (const io::ParseError& e) {
    std::cerr << e.what() << "\n";
    code = std::max(code, static_cast<int>(kExitBadInput));
  } catch (const std::invalid_argument& e) {
    std::cerr << input << ": " << e.what() << "\n";
    code = std::max(code, static_cast<int>(kExitBadInput));
  } catch (const std::exception& e) {
    std::cerr << input << ": " << e.what() << "\n";
    code = std::max(code, 1);
  }
  return std::nullopt;
}

void print_table(const std::string& input, const topology::Identification& id) {
  auto row = [](const std::string& key, const std::string& value) {
    fmt::print("{:<16}{}\n", key, value);
  };
  std::string names;
  for (const auto& c : id.candidates) names += (names.empty() ? "" : ", ") + c.name;
  row("input", input);
  row("type", topology::describe(id) +
                  (id.homfly_known  ? ""
                   : id.jones_known ? "  (by the Alexander and Jones polynomials and linking numbers)"
                                    : "  (by the Alexander polynomial and linking numbers only)"));
  row("candidates", names.empty() ? "none in the table" : names);
  row("components", std::to_string(id.components));
  row("crossings", fmt::format("{} (projection {}; Reidemeister I x{}, II x{})", id.crossings,
                               id.projected_crossings, id.moves.reidemeister_1,
                               id.moves.reidemeister_2));
  row("alexander", id.alexander.to_string("t"));
  row("determinant", std::to_string(id.determinant));
  row("homfly (v,z)", id.homfly_known ? id.homfly.to_string() : "not computed: " + id.homfly_error);
  row("jones", id.jones_known ? id.jones.to_string("t", 2) + (id.homfly_known ? "" : "  (Kauffman bracket)")
                              : "not computed: " + id.jones_error);
  std::string lk;
  for (int x : id.linking_numbers) lk += (lk.empty() ? "" : " ") + std::to_string(x);
  row("linking", lk.empty() ? "-" : lk);
  row("pd", id.pd);
}

int run_identify(const IdentifyArgs& a) {
  if (!options_valid_or_report("identify", a.options)) return kExitBadInput;
  int code = kExitOk;
  if (a.inputs.size() == 1) {
    const auto id = identify_or_report(a, a.inputs.front(), code);
    if (!id) return code;
    if (a.json)
      std::cout << report::identification_json(*id).dump(2) << "\n";
    else
      print_table(a.inputs.front(), *id);
    return kExitOk;
  }
  // Several inputs: one row each, or one JSON object per line naming its input.
  if (!a.json) fmt::print("{:<28} {:<24} {:>5} {:>9} {:>11}\n", "input", "type", "comps", "crossings", "determinant");
  for (const auto& input : a.inputs) {
    const auto id = identify_or_report(a, input, code);
    if (!id) continue;
    if (a.json) {
      nlohmann::json j = report::identification_json(*id);
      j["input"] = input;
      std::cout << j.dump() << "\n";
    } else {
      fmt::print("{:<28} {:<24} {:>5} {:>9} {:>11}\n", input, topology::describe(*id), id->components,
                 id->crossings, id->determinant);
    }
  }
  return code;
}

struct TableArgs {
  std::string data;
  std::string output;
  bool force = false;
};

std::string default_data_dir() { return catalog::reference_data_dir(); }

int run_table(const TableArgs& a) {
  const std::string data = a.data.empty() ? default_data_dir() : a.data;
  topology::TableBuildReport report;
  topology::InvariantTable table;
  try {
    table = topology::build_invariant_table(data, report);
  } catch (const io::ParseError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "taut identify-table: " << e.what() << "\n";
    return 1;
  }
  fmt::print("{} knots, {} links, {} rows; checked: {} Jones polynomials, {} KnotInfo codes, {} "
             "curves\n",
             report.knots, report.links, report.rows, report.jones_checked,
             report.knotinfo_checked, report.curves_checked);
  for (const auto& p : report.problems) std::cerr << "check failed: " << p << "\n";
  if (!report.problems.empty()) {
    std::cerr << "taut identify-table: " << report.problems.size()
              << " checks failed; no table written\n";
    return 1;
  }
  try {
    io::write_file_atomically(a.output, table.to_tsv(), a.force);
  } catch (const std::exception& e) {
    std::cerr << "taut identify-table: " << e.what() << "\n";
    return kExitBadInput;
  }
  fmt::print("wrote {}\n", a.output);
  return kExitOk;
}

}  // namespace

std::function<int()> add_identify_command(CLI::App& app) {
  auto args = std::make_shared<IdentifyArgs>();
  CLI::App* cmd = app.add_subcommand(
      "identify",
      "Knot or link type of a curve or a PD code: Alexander, HOMFLY-PT, Jones, linking numbers, "
      "and the matching prime knots (<= 10 crossings) and links (<= 11 crossings)");
  cmd->add_option("inputs", args->inputs,
                  catalog::curve_spec_help() +
                      "; a file of PD codes (KnotTheory PD[X[...]] or one crossing per line: four labels and the "
                      "handedness). Several: one row each (--json: one JSON object per line)")
      ->required();
  cmd->add_option("--format", args->format, "Curve format when the extension does not tell")
      ->check(CLI::IsMember({"vect", "tsv", "xyz", "txt", "csv", "json"}));
  cmd->add_flag("--json", args->json, "Print a JSON object instead of a table");
  cmd->add_option("--seed", args->options.projection.seed, "Seed of the projection directions")
      ->capture_default_str();
  cmd->add_option("--directions", args->options.directions,
                  "View directions tried; the smallest simplified diagram is used")
      ->capture_default_str();
  cmd->add_option("--homfly-cpu", args->options.homfly.cpu_seconds,
                  "CPU seconds the HOMFLY-PT computation of a large diagram may take")
      ->capture_default_str();
  cmd->add_option("--homfly-max-crossings", args->options.homfly.max_crossings,
                  "Diagrams with more crossings skip HOMFLY-PT (the Alexander and Jones polynomials decide)")
      ->capture_default_str();
  return [args] { return run_identify(*args); };
}

std::function<int()> add_identify_table_command(CLI::App& app) {
  auto args = std::make_shared<TableArgs>();
  CLI::App* cmd = app.add_subcommand(
      "identify-table",
      "Regenerate the invariant table (data/invariants.tsv) from the Knot Atlas PD codes, "
      "checking the Atlas Jones polynomials, the KnotInfo PD codes and the known-type curves");
  cmd->add_option("--data", args->data,
                  "The shared data folder (default: $TAUT_SHARED/data or ../shared/data)");
  cmd->add_option("-o,--output", args->output, "Table file to write")->required();
  cmd->add_flag("--force", args->force, "Replace an existing table file");
  return [args] { return run_table(*args); };
}

}  // namespace taut::cli
