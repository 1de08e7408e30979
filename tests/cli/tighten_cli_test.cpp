// End-to-end tests of `taut tighten`: run directory contract and refusals.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "support/cli.hpp"
#include "taut/catalog/builtin.hpp"
#include "taut/thickness/thickness.hpp"
#include "taut/io/curve_file.hpp"
#include "taut/tighten/vertex_constraints.hpp"

namespace {

namespace fs = std::filesystem;

int run(const std::string& args, std::string* err = nullptr) {
  const auto r = taut::test::run_cli(args, "", 600);
  if (err) *err = r.err;
  return r.code;
}

class TightenCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("taut-tighten-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(TightenCli, WritesTheRunDirectory) {
  const fs::path out = dir_ / "run";
  ASSERT_EQ(run("tighten builtin:trefoil:80 -o '" + out.string() + "' --max-steps 50 --coarsen 1 --resolution 0"), 0);
  for (const char* f : {"final.vect", "final.struts", "log.csv", "summary.json"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  std::ifstream in(out / "summary.json");
  const auto j = nlohmann::json::parse(in);
  for (const char* key :
       {"ropelength", "thickness", "residual", "steps", "cpu_seconds", "wall_seconds",
        "termination", "vertices", "struts", "kinks", "certified_steps", "options"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["steps"], 50);
  EXPECT_EQ(j["termination"], "max_steps");
  EXPECT_LT(j["ropelength"].get<double>(), j["ropelength_initial"].get<double>());
  // The invariant check at start and end (identification).
  EXPECT_EQ(j["type_initial"], "3_1");
  EXPECT_EQ(j["type_final"], "3_1");
  EXPECT_EQ(j["type_preserved"], true);
  std::ifstream log(out / "log.csv");
  std::string header;
  std::getline(log, header);
  EXPECT_EQ(header.rfind("step,wall_s,cpu_s,length,thickness,ropelength,residual,struts,kinks", 0),
            0u);
  std::ifstream struts(out / "final.struts");
  std::string first;
  std::getline(struts, first);
  EXPECT_EQ(first, "STRUTS");
}

TEST_F(TightenCli, RefusesNonEmptyRunDirectoriesAndForeignFiles) {
  const fs::path out = dir_ / "run";
  fs::create_directories(out);
  std::ofstream(out / "notes.txt") << "mine";
  std::string err;
  EXPECT_EQ(run("tighten builtin:trefoil:60 -o '" + out.string() + "' --max-steps 5", &err), 2);
  EXPECT_NE(err.find("not empty"), std::string::npos) << err;
  EXPECT_EQ(run("tighten builtin:trefoil:60 -o '" + out.string() + "' --max-steps 5 --force", &err),
            2);
  EXPECT_NE(err.find("notes.txt"), std::string::npos) << err;
  EXPECT_TRUE(fs::exists(out / "notes.txt"));
  EXPECT_FALSE(fs::exists(out / "final.vect"));
  fs::remove(out / "notes.txt");
  ASSERT_EQ(run("tighten builtin:trefoil:60 -o '" + out.string() + "' --max-steps 5"), 0);
  EXPECT_EQ(run("tighten builtin:trefoil:60 -o '" + out.string() + "' --max-steps 5"), 2);
  EXPECT_EQ(run("tighten builtin:trefoil:60 -o '" + out.string() + "' --max-steps 5 --force"), 0);
}

TEST_F(TightenCli, SigtermWritesTheResultsSoFar) {
  const fs::path out = dir_ / "run";
  // timeout sends SIGTERM after one second; the run would otherwise go on for a minute.
  const std::string cmd = "timeout -s TERM 1 '" TAUT_CLI "' tighten builtin:trefoil:200 -o '" +
                          out.string() + "' --time-limit 60 > /dev/null 2>&1";
  std::system(cmd.c_str());  // timeout reports 124 however the run ended
  std::ifstream in(out / "summary.json");
  ASSERT_TRUE(in.good());
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["termination"], "interrupted");
  EXPECT_GT(j["steps"].get<int>(), 0);
}

using taut::test::slurp;

TEST_F(TightenCli, KilledRunResumedFromItsCheckpointEndsLikeAnUninterruptedOne) {
  const std::string args = " --max-steps 600 --checkpoint-every 50";
  const fs::path whole = dir_ / "whole", killed = dir_ / "killed";
  ASSERT_EQ(run("tighten builtin:trefoil:80 -o '" + whole.string() + "'" + args), 0);
  // Start the same run, SIGKILL it once a checkpoint exists (at a moment that varies), resume.
  // The wait for the first checkpoint (at most 60 s) also covers a sanitizer build: 4 s did not.
  const std::string script =
      "'" TAUT_CLI "' tighten builtin:trefoil:80 -o '" + killed.string() + "'" + args +
      " > /dev/null 2>&1 & pid=$!; for i in $(seq 1 6000); do [ -e '" + killed.string() +
      "/checkpoint.json' ] && break; sleep 0.01; done; sleep 0.$((RANDOM % 5)); kill -9 $pid; "
      "wait $pid 2> /dev/null; true";
  const fs::path script_file = dir_ / "kill.sh";
  std::ofstream(script_file) << script << "\n";
  std::system(("bash '" + script_file.string() + "'").c_str());
  ASSERT_TRUE(fs::exists(killed / "checkpoint.json"));
  ASSERT_EQ(run("tighten builtin:trefoil:80 -o '" + killed.string() + "'" + args + " --resume"), 0);
  EXPECT_EQ(slurp(whole / "final.vect"), slurp(killed / "final.vect"));
  EXPECT_EQ(slurp(whole / "final.struts"), slurp(killed / "final.struts"));
  const auto a = nlohmann::json::parse(slurp(whole / "summary.json"));
  const auto b = nlohmann::json::parse(slurp(killed / "summary.json"));
  for (const char* key : {"ropelength", "residual", "steps", "certified_steps", "struts", "kinks"})
    EXPECT_EQ(a[key], b[key]) << key;
}

TEST_F(TightenCli, KilledAgainAndAgainInEveryStageAndResumedEndsLikeTheUninterruptedRun) {
  // A staged run (coarse start on every 3rd vertex, two doublings back, a polish stage) with a
  // checkpoint every 20 steps, SIGKILLed at random moments and resumed until it finishes (up to
  // 100 rounds: a loaded machine makes less progress per round).
  const std::string args = " --coarsen 3 --max-steps 150 --checkpoint-every 20";
  const fs::path whole = dir_ / "whole", killed = dir_ / "killed";
  ASSERT_EQ(run("tighten builtin:trefoil:90 -o '" + whole.string() + "'" + args), 0);
  const std::string script =
      "cli='" TAUT_CLI "'; out='" + killed.string() + "'; kills=0\n"
      "for round in $(seq 1 100); do\n"
      "  if [ -e \"$out/checkpoint.json\" ]; then \"$cli\" tighten -o \"$out\" --resume > /dev/null 2>&1 & \n"
      "  else \"$cli\" tighten builtin:trefoil:90 -o \"$out\" --force" + args + " > /dev/null 2>&1 & fi\n"
      "  pid=$!; sleep 0.$((RANDOM % 6 + 1)); kill -9 $pid 2> /dev/null && kills=$((kills + 1))\n"
      "  wait $pid 2> /dev/null; code=$?\n"
      "  [ $code -eq 0 ] && break\n"
      "done\n"
      "echo $kills > \"$out.kills\"\n";
  const fs::path script_file = dir_ / "kill.sh";
  std::ofstream(script_file) << script;
  std::system(("bash '" + script_file.string() + "'").c_str());
  const int kills = std::stoi(slurp(dir_ / "killed.kills"));
  EXPECT_GT(kills, 2);  // it was killed in the middle, more than once
  ASSERT_TRUE(fs::exists(killed / "summary.json"));
  const auto cp = nlohmann::json::parse(slurp(killed / "checkpoint.json"));
  ASSERT_EQ(cp["finished"], true);  // it ran to its end
  EXPECT_EQ(slurp(whole / "final.vect"), slurp(killed / "final.vect"));
  EXPECT_EQ(slurp(whole / "final.struts"), slurp(killed / "final.struts"));
  auto a = nlohmann::json::parse(slurp(whole / "summary.json"));
  auto b = nlohmann::json::parse(slurp(killed / "summary.json"));
  for (const char* clock : {"cpu_seconds", "wall_seconds"}) a.erase(clock), b.erase(clock);
  EXPECT_EQ(a, b);
  std::set<std::string> kinds;
  for (const auto& st : a["stages"]) kinds.insert(st["kind"].get<std::string>());
  EXPECT_EQ(kinds, (std::set<std::string>{"coarsen", "restore", "polish"}));
}

TEST_F(TightenCli, WithoutATerminalAProgressLineEveryFewSeconds) {
  // stderr is a pipe here: lines of their own at the interval, none with --progress-every 0.
  std::string err;
  ASSERT_EQ(run("tighten builtin:trefoil:90 -o '" + (dir_ / "a").string() + "' --progress-every 0.05", &err), 0);
  size_t lines = 0;
  for (size_t at = err.find("stage "); at != std::string::npos; at = err.find("stage ", at + 1)) ++lines;
  EXPECT_GT(lines, 3u) << err;
  EXPECT_NE(err.find("residual"), std::string::npos) << err;
  EXPECT_EQ(err.find('\r'), std::string::npos);  // not the terminal's line drawn over itself
  ASSERT_EQ(run("tighten builtin:trefoil:90 -o '" + (dir_ / "b").string() + "' --progress-every 0", &err), 0);
  EXPECT_EQ(err.find("stage "), std::string::npos) << err;
}

TEST_F(TightenCli, AFolderThatCannotBeMadeFailsBeforeTheRun) {
  const fs::path file = dir_ / "a-file";
  std::ofstream(file) << "not a folder\n";
  std::string err;
  EXPECT_EQ(run("tighten builtin:trefoil:90 -o '" + (file / "run").string() + "'", &err), 1);
  EXPECT_NE(err.find("cannot create the run directory"), std::string::npos) << err;
  EXPECT_EQ(err.find("step"), std::string::npos) << err;  // nothing was run
}

TEST_F(TightenCli, AFullDiskEndsTheRunWithAClearErrorAndTheLastCheckpointIntact) {
  const fs::path mnt = dir_ / "small";
  fs::create_directories(mnt);
  if (std::system(("mount -t tmpfs -o size=48k tmpfs '" + mnt.string() + "' 2> /dev/null").c_str()) != 0)
    GTEST_SKIP() << "cannot mount a small tmpfs here (needs root)";
  std::string err;
  const int code = run("tighten builtin:trefoil:90 -o '" + (mnt / "run").string() + "' --checkpoint-every 10", &err);
  const fs::path cp = mnt / "run" / "checkpoint.json";
  const bool have_checkpoint = fs::exists(cp);
  nlohmann::json j;
  bool parses = false;
  if (have_checkpoint) {
    try {
      j = nlohmann::json::parse(slurp(cp));
      parses = true;
    } catch (const std::exception&) {
    }
  }
  std::vector<std::string> temporaries;
  for (const auto& e : fs::directory_iterator(mnt / "run"))
    if (e.path().string().ends_with(".tmp-taut")) temporaries.push_back(e.path().filename().string());
  std::system(("umount '" + mnt.string() + "'").c_str());
  EXPECT_EQ(code, 1);
  EXPECT_NE(err.find("disk full"), std::string::npos) << err;
  ASSERT_TRUE(have_checkpoint);
  EXPECT_TRUE(parses);  // the last checkpoint that was written whole
  EXPECT_GT(j.value("steps", 0L), 0);
  EXPECT_TRUE(temporaries.empty());
}

TEST_F(TightenCli, CtrlCInTheFirstStepsLeavesACheckpointAndExitCode130) {
  const std::string args = " --max-steps 300 --checkpoint-every 100000";  // no periodic checkpoint
  const fs::path whole = dir_ / "whole", cut = dir_ / "cut";
  ASSERT_EQ(run("tighten builtin:trefoil:80 -o '" + whole.string() + "'" + args), 0);
  const std::string cmd = "timeout --preserve-status -s INT 0.2 '" TAUT_CLI "' tighten builtin:trefoil:80 -o '" +
                          cut.string() + "'" + args + " > /dev/null 2>&1";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  ASSERT_TRUE(fs::exists(cut / "checkpoint.json"));
  EXPECT_EQ(nlohmann::json::parse(slurp(cut / "summary.json"))["termination"], "interrupted");
  ASSERT_EQ(run("tighten -o '" + cut.string() + "' --resume"), 0);
  EXPECT_EQ(slurp(whole / "final.vect"), slurp(cut / "final.vect"));
  EXPECT_EQ(slurp(whole / "final.struts"), slurp(cut / "final.struts"));
}

TEST_F(TightenCli, NewtonRunResumedFromItsCheckpointRepeatsTheUninterruptedOne) {
  // The SQP method's memory (damping, back-off) is in the checkpoint too.
  const std::string args = " --method newton --stop-residual 1e-6 --max-steps 800 --checkpoint-every 700";
  const fs::path out = dir_ / "newton";
  ASSERT_EQ(run("tighten builtin:trefoil:60 -o '" + out.string() + "'" + args), 0);
  const auto j = nlohmann::json::parse(slurp(out / "summary.json"));
  EXPECT_EQ(j["method"], "newton");
  EXPECT_GT(j["newton_steps"].get<long>(), 0);
  ASSERT_TRUE(fs::exists(out / "checkpoint.json"));
  const auto cp = nlohmann::json::parse(slurp(out / "checkpoint.json"));
  EXPECT_GT(cp["newton_steps"].get<long>(), 0);  // SQP steps before the checkpoint, and memory
  const std::string final_vect = slurp(out / "final.vect");
  ASSERT_EQ(run("tighten builtin:trefoil:60 -o '" + out.string() + "'" + args + " --resume"), 0);
  EXPECT_EQ(slurp(out / "final.vect"), final_vect);
  const auto again = nlohmann::json::parse(slurp(out / "summary.json"));
  EXPECT_EQ(again["newton_steps"], j["newton_steps"]);
  EXPECT_EQ(again["steps"], j["steps"]);
}

TEST_F(TightenCli, ResumeNeedsACheckpoint) {
  std::string err;
  EXPECT_EQ(run("tighten builtin:trefoil:60 -o '" + (dir_ / "none").string() + "' --resume", &err),
            2);
  EXPECT_NE(err.find("no checkpoint"), std::string::npos) << err;
}

TEST_F(TightenCli, BadInputWritesNothing) {
  const fs::path bad = dir_ / "bowtie.vect";
  std::ofstream(bad) << "VECT\n1 4 0\n-4\n0\n-1 -1 0 1 1 0 1 -1 0 -1 1 0\n";
  const fs::path out = dir_ / "run";
  std::string err;
  EXPECT_EQ(run("tighten '" + bad.string() + "' -o '" + out.string() + "'", &err), 2);
  EXPECT_NE(err.find("intersects itself"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(out));
  const fs::path nan = dir_ / "nan.tsv";
  std::ofstream(nan) << "0 0 0\n1 nan 0\n0 1 0\n";
  EXPECT_EQ(run("tighten '" + nan.string() + "' -o '" + out.string() + "'", &err), 2);
  EXPECT_NE(err.find(":2: expected a coordinate"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(run("tighten builtin:trefoil:80 -o '" + out.string() + "' --kink-tolerance 2", &err), 2);
  EXPECT_NE(err.find("--kink-tolerance"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(out));
  // The library's options are named as the flags that set them, not as its structs' fields.
  EXPECT_EQ(run("tighten builtin:trefoil:80 -o '" + out.string() + "' --tau 0.5", &err), 2);
  EXPECT_NE(err.find("--tau must be >= 1"), std::string::npos) << err;
  EXPECT_EQ(err.find("TightenOptions"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(TightenCli, KinkToleranceReachesTheRunAndItsKinkSet) {
  // A stiff rope (tau 2) is curvature-limited: a 20 % kink tolerance holds more vertex sides
  // than the default 1e-4.
  const fs::path narrow = dir_ / "narrow", wide = dir_ / "wide";
  const std::string common = " --tau 2 --max-steps 30";
  ASSERT_EQ(run("tighten builtin:trefoil:80 -o '" + narrow.string() + "'" + common), 0);
  ASSERT_EQ(run("tighten builtin:trefoil:80 -o '" + wide.string() + "'" + common +
                " --kink-tolerance 0.2"), 0);
  const auto n = nlohmann::json::parse(slurp(narrow / "summary.json"));
  const auto w = nlohmann::json::parse(slurp(wide / "summary.json"));
  EXPECT_NE(w["options"].get<std::string>().find("kink_tolerance=0.2"), std::string::npos);
  EXPECT_NE(n["options"].get<std::string>().find("kink_tolerance=-1"), std::string::npos);
  EXPECT_GT(w["kinks"].get<int>(), n["kinks"].get<int>());
}

}  // namespace

namespace taut::cli {
namespace {

TEST_F(TightenCli, RefinementStagesResampleAndAFinishedRunIsNotResumed) {
  // Checkpoint at step 120 only: in the middle of the second stage (steps 81-160).
  const std::string args = " --refine 1.5,3 --max-steps 80 --checkpoint-every 120";
  const fs::path out = dir_ / "stages";
  ASSERT_EQ(run("tighten builtin:trefoil:200 -o '" + out.string() + "'" + args), 0);
  const auto j = nlohmann::json::parse(slurp(out / "summary.json"));
  ASSERT_EQ(j["stages"].size(), 2u);
  const int coarse = j["stages"][0]["vertices"], fine = j["stages"][1]["vertices"];
  // 1.5 and 3 vertices per unit ropelength of a trefoil (Rop 47.5, then below 40).
  EXPECT_GT(coarse, 50);
  EXPECT_LT(coarse, 75);
  EXPECT_GT(fine, 90);
  EXPECT_LT(fine, coarse * 2);
  EXPECT_EQ(j["vertices"], fine);
  EXPECT_EQ(j["steps"], 160);
  EXPECT_LT(j["stages"][1]["ropelength"].get<double>(), j["ropelength_initial"].get<double>());
  // The last checkpoint is of the finished run: a resume leaves it as it is (resumes in the
  // middle of a stage: tests/tighten/run_directory_test.cpp).
  const auto cp = nlohmann::json::parse(slurp(out / "checkpoint.json"));
  EXPECT_EQ(cp["finished"], true);
  EXPECT_EQ(cp["stages"].size(), 2u);
  const std::string final_vect = slurp(out / "final.vect");
  ASSERT_EQ(run("tighten -o '" + out.string() + "' --resume"), 0);
  EXPECT_EQ(slurp(out / "final.vect"), final_vect);
  const auto again = nlohmann::json::parse(slurp(out / "summary.json"));
  EXPECT_EQ(again["stages"], j["stages"]);
  std::string err;
  EXPECT_EQ(run("tighten builtin:trefoil:200 -o '" + (dir_ / "bad").string() + "' --refine 2,-1",
                &err),
            2);
  EXPECT_NE(err.find("--refine"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(dir_ / "bad"));
}

TEST_F(TightenCli, RefineZeroRunsAStageAtTheCurvesOwnResolution) {
  const fs::path out = dir_ / "zero";
  ASSERT_EQ(run("tighten builtin:trefoil:40 -o '" + out.string() + "' --refine 0,3 --max-steps 60"), 0);
  const auto j = nlohmann::json::parse(slurp(out / "summary.json"));
  ASSERT_EQ(j["stages"].size(), 2u);
  EXPECT_EQ(j["stages"][0]["vertices"], 40);  // as given
  const int fine = j["stages"][1]["vertices"];
  const double rop = j["stages"][0]["ropelength"];
  EXPECT_NEAR(fine, 3 * rop, 3);  // then 3 per unit of the first stage's ropelength
  // ... of the resampled curve's own ropelength, which the second stage only lowered
  EXPECT_GE(fine, 3 * j["stages"][1]["ropelength"].get<double>());
  EXPECT_LT(j["ropelength"].get<double>(), j["ropelength_initial"].get<double>());
}

TEST_F(TightenCli, StageTimeLimitEndsTheStageNotTheRun) {
  // 0.2 CPU s is far too little for a 200-gon to converge: the first stage ends by its budget and
  // the second still runs (its own 0.2 s).
  const fs::path out = dir_ / "budget";
  ASSERT_EQ(run("tighten builtin:trefoil:200 -o '" + out.string() + "' --refine 0,1 --stage-time-limit 0.2"), 0);
  const auto j = nlohmann::json::parse(slurp(out / "summary.json"));
  ASSERT_EQ(j["stages"].size(), 2u);
  EXPECT_EQ(j["stages"][0]["termination"], "time_limit");
  EXPECT_EQ(j["stages"][0]["vertices"], 200);
  EXPECT_LT(j["stages"][1]["vertices"], 60);  // 1 per unit ropelength
  EXPECT_GT(j["stages"][1]["steps"].get<long>(), 0);
  EXPECT_LT(j["cpu_seconds"].get<double>(), 2.0);
}

TEST_F(TightenCli, CoarseStartOnEveryKthVertexThenBackToTheInputResolution) {
  const fs::path out = dir_ / "coarse";
  ASSERT_EQ(run("tighten builtin:trefoil:120 -o '" + out.string() + "' --coarsen 3 --max-steps 60 --resolution 0"), 0);
  const auto j = nlohmann::json::parse(slurp(out / "summary.json"));
  // 40 vertices, then doubling back: 80, 120.
  ASSERT_EQ(j["stages"].size(), 3u);
  EXPECT_EQ(j["stages"][0]["kind"], "coarsen");
  EXPECT_EQ(j["stages"][0]["vertices"], 40);
  EXPECT_EQ(j["stages"][1]["kind"], "restore");
  EXPECT_EQ(j["stages"][1]["vertices"], 80);
  EXPECT_EQ(j["stages"][2]["vertices"], 120);
  // The initial ropelength is the input's, not the coarse polygon's.
  const auto input = thickness::measure_thickness(catalog::builtin_curve("trefoil:120"));
  EXPECT_NEAR(j["ropelength_initial"].get<double>(), input.ropelength, 1e-9);
  EXPECT_EQ(j["vertices"], 120);
  EXPECT_EQ(j["type_preserved"], true);
  EXPECT_LT(j["ropelength"].get<double>(), j["ropelength_initial"].get<double>());
  // Too coarse: refused before anything is written.
  std::string err;
  EXPECT_EQ(run("tighten builtin:trefoil:60 -o '" + (dir_ / "bad").string() + "' --coarsen 10", &err), 2);
  EXPECT_NE(err.find("--coarsen 10 leaves 6 vertices"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(dir_ / "bad"));
}

TEST_F(TightenCli, RopeWithFixedEndsStraightensAndKeepsItsConstraintLines) {
  // A wiggly open rope from (0,0,0) to (10,0,0), both ends fixed.
  std::string vect = "VECT\n# Constraint fixed 0 0 0 0 0\n# Constraint fixed 10 0 0 0 40\n1 41 0\n41\n0\n";
  for (int i = 0; i < 41; ++i) {
    const double x = 0.25 * i;
    vect += std::to_string(x) + " " + std::to_string(0.4 * std::sin(x * 1.2566)) + " " +
            std::to_string(0.3 * std::sin(x * 0.6283)) + "\n";
  }
  const fs::path input = dir_ / "rope.vect";
  std::ofstream(input) << vect;
  const fs::path out = dir_ / "rope";
  ASSERT_EQ(run("tighten '" + input.string() + "' -o '" + out.string() + "' --max-steps 2000"), 0);
  const auto j = nlohmann::json::parse(slurp(out / "summary.json"));
  EXPECT_EQ(j["termination"], "converged");
  EXPECT_TRUE(j["type_preserved"].is_null());  // open: no knot type to keep
  const geom::Link final_link = io::read_curve_file((out / "final.vect").string());
  const auto cons = tighten::parse_vertex_constraints(final_link);
  ASSERT_EQ(cons.size(), 2u);
  const geom::Vec3 a = final_link.components[0].vertex(0), b = final_link.components[0].vertex(40);
  EXPECT_LT((a - cons[0].point).norm(), 1e-12);
  EXPECT_LT((b - cons[1].point).norm(), 1e-12);
  // Straight between the ends: its length is their distance.
  EXPECT_NEAR(geom::component_length(final_link.components[0]), (b - a).norm(), 1e-3 * (b - a).norm());
  std::string err;
  EXPECT_EQ(run("tighten '" + input.string() + "' -o '" + (dir_ / "bad").string() + "' --refine 4", &err), 2);
  EXPECT_NE(err.find("constraint lines"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(dir_ / "bad"));
}

}  // namespace
}  // namespace taut::cli

// A run refused before its first step (a stage's curve cannot be made) leaves no run directory;
// a result far too thin for the default resolution keeps its counts instead of failing after
// the run (a fuzzed 5-vertex curve of Rop_p 6.8e6 would need 2.7e7 vertices).
TEST_F(TightenCli, RefusalsLeaveNothingAndAnImpossiblePolishIsSkipped) {
  std::string err;
  const fs::path refused = dir_ / "refused";
  EXPECT_EQ(run("tighten builtin:trefoil:60 -o '" + refused.string() + "' --refine 1e6", &err), 2);
  EXPECT_NE(err.find("at most 1000000"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(refused));
  const fs::path input = dir_ / "thin.vect";
  std::ofstream(input) << "VECT 1 5 0\n-5\n0\n0 20 9001  1 1 0  0 1 5  0 0 1  1 1 5\n";
  const fs::path thin = dir_ / "thin";
  ASSERT_EQ(run("tighten '" + input.string() + "' -o '" + thin.string() + "' --max-steps 2", &err), 0) << err;
  const auto summary = nlohmann::json::parse(taut::test::slurp(thin / "summary.json"));
  EXPECT_EQ(summary["vertices"], 5);
  for (const auto& stage : summary["stages"]) EXPECT_NE(stage["kind"], "polish");
}
