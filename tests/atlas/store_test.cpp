#include "taut/atlas/store.hpp"

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <random>
#include <set>
#include <thread>

#include "support/temp_dir.hpp"

namespace taut::atlas {
namespace {

namespace fs = std::filesystem;

TEST(AtlasStore, OneRowPerInputAndSettingsThatSurvivesReopening) {
  const fs::path dir = test::fresh_dir("atlas-store");
  const std::string db = (dir / "a.sqlite").string();
  {
    Store store(db);
    Row r;
    r.input = "k.vect";
    r.name = "k";
    r.settings = "s1";
    r.knot_type = "3_1";
    r.ropelength = 33.5;
    r.steps = 10;
    r.type_preserved = true;
    store.put(r);
    r.ropelength = 32.9;  // the same run again replaces its row
    store.put(r);
    r.settings = "s2";
    store.put(r);
    EXPECT_EQ(store.rows().size(), 2u);
  }
  const Store again(db);
  const auto row = again.find("k.vect", "s1");
  ASSERT_TRUE(row.has_value());
  EXPECT_DOUBLE_EQ(row->ropelength, 32.9);
  EXPECT_EQ(row->knot_type, "3_1");
  EXPECT_TRUE(row->type_preserved);
  EXPECT_FALSE(again.find("k.vect", "s3").has_value());
  EXPECT_THROW(Store((dir / "no" / "such" / "dir.sqlite").string()), std::runtime_error);
  fs::remove_all(dir);
}

Row numbered_row(int i) {
  Row r;
  r.input = "k" + std::to_string(i) + ".vect";
  r.name = "k" + std::to_string(i);
  r.settings = "s";
  r.knot_type = "3_1";
  r.vertices = 100 + i;
  r.ropelength = 32 + i;
  r.rundir = std::string(2000, 'x');  // rows that span pages
  r.type_preserved = true;
  return r;
}

// A child process writes rows and reports each one finished through a pipe; it is SIGKILLed at a
// random moment, again and again. After each kill the database passes SQLite's integrity check
// and holds every row reported finished, whole.
TEST(AtlasStore, SigkillDuringWritesKeepsEveryFinishedRowAndAnIntactFile) {
  const fs::path dir = test::fresh_dir("atlas-store-kill");
  const std::string db = (dir / "a.sqlite").string();
  std::mt19937 random(7);
  std::set<int> finished;
  int next = 0, killed_mid_write = 0;
  for (int round = 0; round < 12; ++round) {
    int fds[2];
    ASSERT_EQ(pipe(fds), 0);
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      close(fds[0]);
      Store store(db);
      for (int i = next;; ++i) {
        store.put(numbered_row(i));
        if (write(fds[1], &i, sizeof i) != sizeof i) _exit(1);
      }
    }
    close(fds[1]);
    std::this_thread::sleep_for(std::chrono::milliseconds(std::uniform_int_distribution<int>(20, 120)(random)));
    kill(pid, SIGKILL);
    int status = 0;
    waitpid(pid, &status, 0);
    EXPECT_TRUE(WIFSIGNALED(status));
    int i = 0, reported = 0;
    while (read(fds[0], &i, sizeof i) == sizeof i) {
      finished.insert(i);
      ++reported;
    }
    close(fds[0]);
    next = finished.empty() ? 0 : *finished.rbegin() + 1;
    const Store store(db);
    ASSERT_EQ(store.integrity(), "ok") << "round " << round;
    const auto rows = store.rows();
    for (const int k : finished) {
      const auto row = store.find(numbered_row(k).input, "s");
      ASSERT_TRUE(row.has_value()) << "row " << k << " was reported finished, round " << round;
      EXPECT_EQ(row->vertices, 100 + k);
      EXPECT_EQ(row->rundir.size(), 2000u);
    }
    // The row in flight is there whole or not at all.
    killed_mid_write += rows.size() > finished.size();
    EXPECT_LE(rows.size(), finished.size() + 1);
    EXPECT_GT(reported, 0) << "the child wrote nothing before its kill: round " << round;
  }
  EXPECT_GT(finished.size(), 12u);
  RecordProperty("kills_after_an_unreported_row", killed_mid_write);
  fs::remove_all(dir);
}

// The next atlas runs a failed row again (the worker died, the disk was full), not a finished
// row or a refused input.
TEST(AtlasStore, AFailedRowIsRunAgainAFinishedOrRefusedOneIsNot) {
  Row r;
  r.termination = "converged";
  EXPECT_TRUE(needs_no_rerun(r));
  r.termination = "refused";
  EXPECT_TRUE(needs_no_rerun(r));
  r.termination = "failed";
  EXPECT_FALSE(needs_no_rerun(r));
}

}  // namespace
}  // namespace taut::atlas
