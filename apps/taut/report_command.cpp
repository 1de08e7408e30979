// `taut report RUNDIR [-o report.html]`: the self-contained HTML report of a run directory, and
// the --report of tighten, adsorb and inflate. Parsing and printing only: the report is
// report::build_report's.

#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "taut/io/curve_file.hpp"
#include "taut/io/parse_error.hpp"
#include "taut/report/report.hpp"

namespace taut::cli {

int write_report_file(const std::string& rundir, const std::string& output, bool overwrite) {
  const std::string path =
      output.empty() ? (std::filesystem::path(rundir) / "report.html").string() : output;
  report::Report r;
  try {
    r = report::build_report(rundir);
    io::write_file_atomically(path, r.html, overwrite);
  } catch (const io::ParseError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "taut report: " << e.what() << "\n";
    return kExitBadInput;
  }
  std::string what = fmt::format("{} frames", r.frames);
  if (r.kind == report::RunKind::tighten)
    what += fmt::format(", {} struts, {} kinked regions", r.struts, r.kinked_regions);
  if (r.surface_triangles > 0)
    what += fmt::format(", surface of {} triangles", r.surface_triangles);
  std::cout << fmt::format("report: {} ({:.0f} kB; {})\n", path,
                           static_cast<double>(r.html.size()) / 1024, what);
  for (const std::string& note : r.notes) std::cout << "  note: " << note << "\n";
  return kExitOk;
}

namespace {

struct ReportArgs {
  std::string rundir, output;
  bool force = false;
};

}  // namespace

std::function<int()> add_report_command(CLI::App& app) {
  auto args = std::make_shared<ReportArgs>();
  CLI::App* cmd = app.add_subcommand("report",
                                     "One self-contained HTML file of a run (tighten, adsorb, "
                                     "inflate): interactive 3D tube with struts, "
                                     "curvature colours, the surface and a player over the run's "
                                     "frames; plots; the summary. Works "
                                     "offline and makes no network request");
  cmd->add_option("rundir", args->rundir, "Run directory of taut tighten, adsorb or inflate")
      ->required();
  cmd->add_option("-o,--output", args->output, "HTML file to write (default RUNDIR/report.html)");
  cmd->add_flag("--force", args->force, "Replace an existing file");
  return [args] { return write_report_file(args->rundir, args->output, args->force); };
}

}  // namespace taut::cli
