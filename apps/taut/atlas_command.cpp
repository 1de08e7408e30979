// `taut atlas INPUTS... --db atlas.sqlite`: many tightenings, one row each in SQLite, with a local
// pool of worker processes or (with --mpi, under mpirun) a coordinator and worker ranks;
// `taut atlas --db atlas.sqlite --summary [--against TABLE.csv]`: the results as a table.
// Parsing, processes and printing only: jobs, runs, store, pool and pages are libtaut's (atlas/,
// report/atlas_page).

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>

#include "atlas_mpi.hpp"
#include "commands.hpp"
#include "taut/atlas/jobs.hpp"
#include "taut/atlas/pool.hpp"
#include "taut/atlas/run_row.hpp"
#include "taut/atlas/settings.hpp"
#include "taut/atlas/shipped.hpp"
#include "taut/atlas/store.hpp"
#include "taut/atlas/summary.hpp"
#include "taut/catalog/curve_spec.hpp"
#include "taut/io/curve_file.hpp"
#include "taut/report/atlas_page.hpp"

namespace taut::cli {
namespace {

namespace fs = std::filesystem;

std::atomic<bool> g_stop{false};
void request_stop(int) { g_stop = true; }

// Components with fewer vertices than this are stick polygons: their corners are rounded first.

struct AtlasArgs {
  std::vector<std::string> inputs;
  std::string table;  ///< --table: types of the reference table, added to the inputs
  std::string db, runs, format = "text", against, output, export_dir, import_dir, page, shipped;
  int jobs = 1;
  atlas::RunSettings run;  ///< what each run is given (the database's settings key)
  bool summary = false, mpi = false;
  // One run in a process of its own (what the pool's workers start): its row goes to row_file.
  std::string run_one_input, run_one_name, row_file;
};

std::string last_line(const fs::path& log) {
  std::ifstream in(log);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last;
}

// Runs `taut ARGS` as a child that dies with us (so a killed atlas leaves no orphan writing into
// its run directory), output to `log`; its exit code, or -1. The child runs this process's own
// image (/proc/self/exe), not the file at its path: an atlas of days survives taut being rebuilt or
// upgraded under it (the children of one that exec'd the path failed with 127 while it was relinked).
int run_child(const std::vector<std::string>& args, const fs::path& log) {
  const std::string self = fs::read_symlink("/proc/self/exe").string();
  const pid_t pid = fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      dup2(fd, STDOUT_FILENO);
      dup2(fd, STDERR_FILENO);
      close(fd);
    }
    std::vector<char*> argv{const_cast<char*>(self.c_str())};
    for (const auto& s : args) argv.push_back(const_cast<char*>(s.c_str()));
    argv.push_back(nullptr);
    execv("/proc/self/exe", argv.data());
    _exit(127);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// The arguments of `taut atlas` that run one job in a child process.
std::vector<std::string> child_arguments(const AtlasArgs& a, const atlas::Job& job,
                                         const fs::path& row_file) {
  std::vector<std::string> args = {"atlas", "--db", a.db, "--runs", a.runs, "--run-one", job.input,
                                   "--name", job.name, "--row-file", row_file.string()};
  const auto settings = a.run.arguments();
  args.insert(args.end(), settings.begin(), settings.end());
  return args;
}

std::string row_line(const atlas::Row& r) {
  if (!r.error.empty()) return fmt::format("{:<12} {}: {}", r.name, r.termination == "refused" ? "refused" : "failed", r.error);
  return fmt::format(
      "{:<12} {:<10} Rop_p {:>10.4f}  residual {:.2e}  {:>6} steps  {:>6.1f} CPU s  {}{}", r.name,
      r.knot_type, r.ropelength, r.residual, r.steps, r.cpu_seconds, r.termination,
      r.type_preserved ? "" : "  TYPE NOT PRESERVED");
}

// The published values of --against (none without it).
std::map<std::string, atlas::Published> published_of(const AtlasArgs& a) {
  return a.against.empty() ? std::map<std::string, atlas::Published>{} : atlas::read_published(a.against);
}

int run_summary(const AtlasArgs& a) {
  try {
    if (!fs::exists(a.db)) throw std::invalid_argument(a.db + ": no such database");
    const atlas::Store store(a.db);
    const auto published = published_of(a);
    const std::string table = atlas::summary_table(store.rows(), a.format, published);
    if (a.output.empty())
      std::cout << table;
    else
      io::write_file_atomically(a.output, table, false);
  } catch (const std::exception& e) {
    std::cerr << "taut atlas: " << e.what() << "\n";
    return kExitBadInput;
  }
  return kExitOk;
}

// `--export DIR`: the rows of these settings with their final curves, as a shipped atlas (atlas/shipped.hpp).
int run_export(const AtlasArgs& a) {
  try {
    if (!fs::exists(a.db)) throw std::invalid_argument(a.db + ": no such database");
    if (fs::exists(a.export_dir) && !fs::is_empty(a.export_dir) && !fs::exists(fs::path(a.export_dir) / "atlas.csv"))
      throw std::invalid_argument(a.export_dir + ": exists and is not a shipped atlas (no atlas.csv); refusing to write into it");
    const atlas::Store store(a.db);
    const std::string settings = a.run.key();
    std::vector<atlas::ShippedCurve> curves;
    int other_settings = 0, without_result = 0;
    for (const auto& row : store.rows()) {
      if (row.settings != settings) {
        ++other_settings;
        continue;
      }
      if (!row.error.empty()) {
        ++without_result;
        continue;
      }
      if (row.rundir.empty()) continue;  // imported from a shipped atlas: its curve is shipped already
      curves.push_back(atlas::ship(row, io::read_curve_file((fs::path(row.rundir) / "final.vect").string())));
      std::cout << fmt::format("{:<10} {:<16} Rop_p {:.6f}  smooth {:.6f}  {} vertices\n", curves.back().row.name,
                               curves.back().row.type, curves.back().row.rop_p, curves.back().row.smooth_rop,
                               curves.back().row.vertices);
    }
    atlas::write_shipped(a.export_dir, curves);
    std::cout << fmt::format("{} rows shipped to {}/atlas.csv ({} without a result, {} of other settings left out)\n",
                             curves.size(), a.export_dir, without_result, other_settings);
  } catch (const std::exception& e) {  // a missing database, a malformed shipped table
    std::cerr << "taut atlas: " << e.what() << "\n";
    return kExitBadInput;
  }
  return kExitOk;
}

// `--import DIR`: the rows of a shipped atlas into the database (those of these settings; a row the
// database has is kept), so that the atlas runs only what the shipped one lacks.
int run_import(const AtlasArgs& a) {
  try {
    const auto shipped = atlas::read_shipped(a.import_dir);
    atlas::Store store(a.db);
    int added = 0, other = 0;
    for (const auto& s : shipped) {
      if (s.settings != a.run.key()) {
        ++other;
        continue;
      }
      if (const auto row = store.find(s.input, s.settings); row && atlas::needs_no_rerun(*row)) continue;
      store.put(atlas::row_of_shipped(s));
      ++added;
    }
    std::cout << fmt::format("{} rows of {} imported into {} ({} of other settings left out)\n", added,
                             a.import_dir, a.db, other);
  } catch (const std::exception& e) {
    std::cerr << "taut atlas: " << e.what() << "\n";
    return kExitBadInput;
  }
  return kExitOk;
}

// `--page FILE --shipped DIR`: the atlas's web page (report/atlas_page.hpp).
int run_page(const AtlasArgs& a) {
  try {
    const auto published = published_of(a);
    const report::AtlasPage page = report::build_atlas_page(a.shipped, published);
    io::write_file_atomically(a.page, page.html, false);
    std::cout << fmt::format("wrote {} ({} types)\n", a.page, page.types);
  } catch (const std::exception& e) {
    std::cerr << "taut atlas: " << e.what() << "\n";
    return kExitBadInput;
  }
  return kExitOk;
}

// The reference table of Ashton et al.'s Tables 3-5 in the shared data (TAUT_SHARED).
std::string reference_table() {
  return catalog::reference_data_dir() + "/reference_values/ashton2011_ropelength.csv";
}

int run_atlas(AtlasArgs& a) {
  if (!a.page.empty() || !a.shipped.empty()) {
    if (a.page.empty() || a.shipped.empty()) {
      std::cerr << "taut atlas: --page FILE and --shipped DIR go together\n";
      return kExitBadInput;
    }
    return run_page(a);
  }
  if (a.db.empty()) {
    std::cerr << "taut atlas: --db is required (except for --page)\n";
    return kExitBadInput;
  }
  if (a.summary) return run_summary(a);
  if (!a.export_dir.empty()) return run_export(a);
  if (!a.import_dir.empty()) return run_import(a);
  if (!a.table.empty()) {
    try {
      const auto names = atlas::table_selection(a.table, reference_table());
      a.inputs.insert(a.inputs.end(), names.begin(), names.end());
    } catch (const std::invalid_argument& e) {
      std::cerr << "taut atlas: " << e.what() << "\n";
      return kExitBadInput;
    }
  }
  if (a.inputs.empty() && a.run_one_input.empty()) {
    std::cerr << "taut atlas: give INPUTS (files, folders, catalog names), --table, or --summary\n";
    return kExitBadInput;
  }
  if (a.jobs < 1) {
    std::cerr << "taut atlas: expected --jobs >= 1\n";
    return kExitBadInput;
  }
  try {
    a.run.validate();
  } catch (const std::invalid_argument& e) {
    std::cerr << "taut atlas: " << e.what() << "\n";
    return kExitBadInput;
  }
  if (a.runs.empty()) a.runs = fs::path(a.db).replace_extension(".runs").string();
  const std::string settings = a.run.key();
  if (!a.run_one_input.empty()) {  // the child of a worker
    // Ctrl-C reaches the whole process group: the run stops with a checkpoint to resume from.
    std::signal(SIGINT, request_stop);
    std::signal(SIGTERM, request_stop);
    const atlas::Row row =
        atlas::run_row({a.run_one_input, a.run_one_name}, a.run, a.runs, [] { return !g_stop.load(); });
    io::write_file_atomically(a.row_file, row_to_json(row).dump() + "\n", true);
    return kExitOk;
  }
  // Each run in a child process: a crash fails one row, and libhomfly's garbage collector (used
  // by the identification) never sees more than one thread.
  auto runner = [&](const atlas::Job& job) {
    fs::create_directories(a.runs);
    const fs::path row_file = fs::path(a.runs) / (job.name + ".row.json");
    fs::remove(row_file);
    const int code =
        run_child(child_arguments(a, job, row_file), fs::path(a.runs) / (job.name + ".atlas.log"));
    std::ifstream in(row_file);
    if (code != 0 || !in) {
      atlas::Row row;
      row.input = job.input;
      row.name = job.name;
      row.settings = settings;
      row.termination = "failed";
      row.error = fmt::format("the run's process ended with {}: {}", code,
                              last_line(fs::path(a.runs) / (job.name + ".atlas.log")));
      return row;
    }
    atlas::Row row = row_from_json(nlohmann::json::parse(in));
    in.close();
    fs::remove(row_file);
    return row;
  };
  if (a.mpi) return run_atlas_mpi(a.db, a.inputs, settings, runner, row_line);
  std::vector<atlas::Job> jobs;
  try {
    jobs = atlas::expand_inputs(a.inputs);
  } catch (const std::invalid_argument& e) {
    std::cerr << "taut atlas: " << e.what() << "\n";
    return kExitBadInput;
  }
  try {
    atlas::Store store(a.db);
    std::vector<atlas::Job> pending;
    for (const auto& j : jobs)
      if (const auto row = store.find(j.input, settings); !row || !atlas::needs_no_rerun(*row)) pending.push_back(j);
    std::cout << fmt::format("{} inputs, {} done earlier, {} to run with {} workers; runs in {}/\n",
                             jobs.size(), jobs.size() - pending.size(), pending.size(), a.jobs,
                             a.runs);
    std::signal(SIGINT, request_stop);
    std::signal(SIGTERM, request_stop);
    int failed = 0, refusals = 0;
    try {
      atlas::run_pool(
          pending, a.jobs, runner,
          [&](const atlas::Row& r) {
            // An interrupted run is not a result: the next atlas resumes it from its checkpoint.
            if (r.termination == "interrupted") return;
            store.put(r);
            failed += !r.error.empty();
            refusals += r.termination == "refused";
            if (r.termination == "refused") std::cerr << r.error << "\n";
            std::cout << row_line(r) << std::endl;
          },
          [] { return !g_stop.load(); });
    } catch (const std::runtime_error& e) {  // a row could not be stored (a full disk)
      std::cerr << "taut atlas: " << e.what() << "\ntaut atlas: the rows stored before are kept; make room and "
                   "run the same command again to go on\n";
      return kExitRunFailed;
    }
    if (g_stop) {
      std::cout
          << "interrupted: the runs in flight finished; run the same command again to go on\n";
      return kExitRunFailed;
    }
    std::cout << fmt::format(
        "done: {} rows in {}{}\n", store.rows().size(), a.db,
        failed ? fmt::format(", {} failed (see their error column)", failed) : "");
    // Exit 2 when some input was not a curve (as every command does for bad input), 1 when a
    // run failed.
    return refusals ? kExitBadInput : failed ? kExitRunFailed : kExitOk;
  } catch (const std::exception& e) {
    std::cerr << "taut atlas: " << e.what() << "\n";
    return kExitBadInput;
  }
}

}  // namespace

std::function<int()> add_atlas_command(CLI::App& app) {
  auto a = std::make_shared<AtlasArgs>();
  CLI::App* cmd = app.add_subcommand(
      "atlas",
      "Many tightenings into one SQLite database (one row per input: type, Rop_p, smooth Rop, "
      "residual, "
      "steps, CPU s, type preserved), with a local pool of workers or MPI ranks; re-running skips "
      "finished rows and resumes interrupted runs");
  cmd->add_option("inputs", a->inputs,
                  "Curve files, folders of curve files, catalog names (builtin:..., torus:P,Q)");
  cmd->add_option("--table", a->table,
                  "Add the types of Ashton et al.'s Tables 3-5 (the reference data's ashton2011_ropelength.csv): "
                  "knots, links or all, optionally <=N crossings, e.g. knots<=10,links<=9 (all 379 rows)");
  cmd->add_option("--db", a->db, "SQLite database of the results (required, except for --page)");
  cmd->add_option("--runs", a->runs, "Folder of the run directories (default: DB name with .runs)");
  cmd->add_option("--jobs", a->jobs, "Worker processes run at once")->capture_default_str();
  cmd->add_option("--refine", a->run.refine,
                  "Refinement stages of each tightening (vertices per unit ropelength)")
      ->delimiter(',');
  cmd->add_option("--stop-residual", a->run.stop_residual, "Stop each run at this residual")
      ->capture_default_str();
  cmd->add_option("--time-limit-per-run", a->run.time_limit, "CPU seconds per run (0: none)")
      ->capture_default_str();
  cmd->add_option("--max-steps-per-run", a->run.max_steps, "Steps per stage of each run (0: no limit)")
      ->capture_default_str();
  cmd->add_option("--stage-time-limit", a->run.stage_time_limit,
                  "CPU seconds per stage of each run, within --time-limit-per-run (0: none; e.g. "
                  "--refine 0,2,4 --stage-time-limit 20 always reaches the last stage)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--coarsen", a->run.coarsen,
                  "Coarse start of each run on every K-th vertex (1: none; default: chosen by the pipeline, "
                  "as for taut tighten)")
      ->check(CLI::Range(1, 1000));
  cmd->add_option("--resolution", a->run.resolution,
                  "Vertices per unit ropelength each result has at least (0: the start's counts; default: "
                  "as for taut tighten)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--relax", a->run.relax, "Relax each start first: auto (rough starts, as taut tighten), yes or no")
      ->check(CLI::IsMember({"auto", "yes", "no"}))
      ->capture_default_str();
  cmd->add_flag("--mpi", a->mpi,
                "Under mpirun: rank 0 owns the database, the other ranks run the jobs");
  cmd->add_flag("--summary", a->summary, "Print the table of results instead of running");
  cmd->add_option("--export", a->export_dir,
                  "Instead of running: write the rows of these settings as a shipped atlas into DIR (each final curve "
                  "at thickness 1/2 in DIR/curves/, its row measured again from that file in DIR/atlas.csv; "
                  "rows already there are kept or replaced by name)");
  cmd->add_option("--page", a->page,
                  "Instead of running: write the atlas's web page to this file (refused if it exists): the rows of "
                  "--shipped DIR against --against, a panel per type with its 3D view, struts, contact map and curvature");
  cmd->add_option("--shipped", a->shipped, "The shipped atlas folder --page reads (e.g. data/atlas)");
  cmd->add_option("--import", a->import_dir,
                  "Instead of running: add the rows of these settings of a shipped atlas folder (e.g. data/atlas) "
                  "to the database, so that the next atlas runs only the rows it lacks");
  cmd->add_option("--format", a->format, "Summary format")
      ->check(CLI::IsMember({"text", "csv", "html"}));
  cmd->add_option("--against", a->against,
                  "CSV of published values: knot,rop_p[,rop], or the reference table "
                  "(../shared/data/reference_values/ashton2011_ropelength.csv: type, thistlethwaite, rop_p, rop, "
                  "confidence); adds ours / published for Rop_p and for the smooth bound against Rop, and whether "
                  "ours is lower");
  cmd->add_option("-o,--output", a->output,
                  "Write the summary to this file (refused if it exists)");
  // Internal: what a worker starts for one job.
  cmd->add_option("--run-one", a->run_one_input)->group("");
  cmd->add_option("--name", a->run_one_name)->group("");
  cmd->add_option("--row-file", a->row_file)->group("");
  return [a] { return run_atlas(*a); };
}

}  // namespace taut::cli
