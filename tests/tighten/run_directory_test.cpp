// The run directory of a tightening: checkpoints that carry the plan, resumes that repeat the
// uninterrupted run in every kind of stage, and a finished run that a resume leaves alone.

#include "taut/tighten/run_directory.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "support/cli.hpp"
#include "taut/catalog/builtin.hpp"

namespace taut::tighten {
namespace {

namespace fs = std::filesystem;
using taut::test::slurp;

class RunDirectory : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("taut-rundir-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  RunRequest request(const std::string& name, const PipelineOptions& options, long every) const {
    RunRequest r;
    r.input_name = "builtin:trefoil:120";
    r.input = catalog::builtin_curve("trefoil:120");
    r.options = options;
    r.dir = (dir_ / name).string();
    r.checkpoint_every = every;
    return r;
  }
  fs::path dir_;
};

// Rows of log.csv without the clock columns (wall_s, cpu_s differ between runs).
std::vector<std::string> log_without_clocks(const std::string& log) {
  std::vector<std::string> rows;
  std::istringstream in(log);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    std::string kept;
    for (size_t k = 0; k < cells.size(); ++k)
      if (k != 1 && k != 2) kept += cells[k] + ",";
    rows.push_back(kept);
  }
  return rows;
}

void expect_same_results(const fs::path& a, const fs::path& b) {
  EXPECT_EQ(slurp(a / "final.vect"), slurp(b / "final.vect"));
  EXPECT_EQ(slurp(a / "final.struts"), slurp(b / "final.struts"));
  EXPECT_EQ(log_without_clocks(slurp(a / "log.csv")), log_without_clocks(slurp(b / "log.csv")));
  auto ja = nlohmann::json::parse(slurp(a / "summary.json")), jb = nlohmann::json::parse(slurp(b / "summary.json"));
  for (const char* clock : {"cpu_seconds", "wall_seconds"}) ja.erase(clock), jb.erase(clock);
  EXPECT_EQ(ja, jb);
}

// A coarse start on every 3rd vertex (40 vertices), then 80 and 120: three stages of two kinds.
PipelineOptions staged() {
  PipelineOptions o;
  o.coarsen = 3;
  o.tighten.max_steps = 60;
  o.resolution = 0;  // no polish stage (its resume is that of any stage)
  return o;
}

TEST_F(RunDirectory, InterruptedInEveryStageAndResumedEndsLikeTheUninterruptedRun) {
  const RunOutcome whole = tighten_in_directory(request("whole", staged(), 25));
  ASSERT_EQ(whole.state.records.size(), 3u);
  EXPECT_EQ(whole.summary["stages"][0]["kind"], "coarsen");
  EXPECT_EQ(whole.summary["stages"][1]["kind"], "restore");
  EXPECT_EQ(whole.summary["vertices"], 120);
  // Steps 1 (before any periodic checkpoint), 37 (coarse stage), 95 and 170 (the two restores).
  for (const long stop_at : {1L, 37L, 95L, 170L}) {
    const std::string name = "cut" + std::to_string(stop_at);
    const RunOutcome cut =
        tighten_in_directory(request(name, staged(), 25), [&](const TightenProgress& p, int) { return p.step < stop_at; });
    ASSERT_TRUE(cut.result.interrupted) << stop_at;
    EXPECT_EQ(cut.summary["termination"], "interrupted");
    const auto cp = nlohmann::json::parse(slurp(dir_ / name / "checkpoint.json"));
    EXPECT_EQ(cp["steps"], stop_at);  // the checkpoint is of the interruption itself
    RunRequest resume = request(name, PipelineOptions{}, 25);  // a resume ignores the options given
    resume.resume = true;
    const RunOutcome resumed = tighten_in_directory(resume);
    EXPECT_FALSE(resumed.already_finished);
    expect_same_results(dir_ / "whole", dir_ / name);
  }
}

TEST_F(RunDirectory, RefinementStageResumedRepeatsTheUninterruptedRun) {
  PipelineOptions o;
  o.refine = {1.5, 3};
  o.tighten.max_steps = 50;
  tighten_in_directory(request("whole", o, 20));
  tighten_in_directory(request("cut", o, 20), [](const TightenProgress& p, int stage) { return !(stage == 1 && p.step > 70); });
  RunRequest resume = request("cut", o, 20);
  resume.resume = true;
  tighten_in_directory(resume);
  expect_same_results(dir_ / "whole", dir_ / "cut");
}

// A kill can leave checkpoint.vect and log.csv of step 100 beside checkpoint.json of step 50: the
// resume must start from step 50 as a whole.
TEST_F(RunDirectory, KillBetweenTheCheckpointsFilesResumesFromTheOlderCheckpointAsAWhole) {
  PipelineOptions o;
  o.coarsen = 1;
  o.resolution = 0;
  o.tighten.max_steps = 200;
  o.tighten.stop_residual = 0;
  tighten_in_directory(request("whole", o, 50));
  const fs::path cut = dir_ / "cut";
  std::string json_at_50;
  tighten_in_directory(request("cut", o, 50), [&](const TightenProgress& p, int) {
    if (p.step == 51) json_at_50 = slurp(cut / "checkpoint.json");
    return p.step < 100;
  });
  ASSERT_FALSE(json_at_50.empty());
  ASSERT_NE(slurp(cut / "checkpoint.json"), json_at_50);
  std::ofstream(cut / "checkpoint.json", std::ios::trunc) << json_at_50;
  RunRequest resume = request("cut", o, 50);
  resume.resume = true;
  tighten_in_directory(resume);
  expect_same_results(dir_ / "whole", cut);
  EXPECT_EQ(log_without_clocks(slurp(cut / "log.csv")).size(), 201u);  // each step once, and the header
}

TEST_F(RunDirectory, ResumingAFinishedRunChangesNothing) {
  PipelineOptions o = staged();
  tighten_in_directory(request("done", o, 25));
  const fs::path done = dir_ / "done";
  std::map<std::string, std::string> before;
  for (const auto& f : run_directory_files()) before[f] = slurp(done / f);
  RunRequest resume = request("done", o, 25);
  resume.resume = true;
  const RunOutcome again = tighten_in_directory(resume);
  EXPECT_TRUE(again.already_finished);
  EXPECT_EQ(again.summary["steps"], nlohmann::json::parse(before["summary.json"])["steps"]);
  for (const auto& f : run_directory_files()) EXPECT_EQ(slurp(done / f), before[f]) << f;
}

TEST_F(RunDirectory, ResumeNeedsACheckpointAndReadsItsPlan) {
  RunRequest r = request("none", staged(), 25);
  r.resume = true;
  EXPECT_THROW(tighten_in_directory(r), std::invalid_argument);
  // The plan is in the checkpoint: a coarse start of K = 3 with its two restores.
  PipelineOptions o = staged();
  tighten_in_directory(request("cut", o, 25), [](const TightenProgress& p, int) { return p.step < 10; });
  const PipelineState st = read_checkpoint((dir_ / "cut").string());
  EXPECT_EQ(st.plan.coarsen, 3);
  ASSERT_EQ(st.plan.stages.size(), 3u);
  EXPECT_EQ(st.plan.stages[2].kind, StageKind::restore);
  EXPECT_EQ(st.plan.tighten.max_steps, 60);
  EXPECT_EQ(st.input.vertex_count(), 120);
  EXPECT_EQ(st.link.vertex_count(), 40);
  // A checkpoint round-trips exactly (but for the log, which is read from log.csv beside it).
  auto json = state_to_json(st), again = state_to_json(state_from_json(json, "cp"));
  json.erase("log_bytes"), again.erase("log_bytes");
  EXPECT_EQ(again, json);
}

}  // namespace
}  // namespace taut::tighten
