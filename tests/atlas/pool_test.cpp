#include "taut/atlas/pool.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <set>
#include <stdexcept>

namespace taut::atlas {
namespace {

TEST(AtlasPool, RunsEveryJobOnceAndAThrowFailsOnlyItsRow) {
  std::vector<Job> jobs;
  for (int i = 0; i < 30; ++i) jobs.push_back({"in" + std::to_string(i), "n" + std::to_string(i)});
  std::set<std::string> done;
  int failed = 0;
  run_pool(
      jobs, 3,
      [](const Job& j) {
        if (j.name == "n7") throw std::runtime_error("bad input");
        Row r;
        r.input = j.input;
        r.name = j.name;
        return r;
      },
      [&](const Row& r) {
        EXPECT_TRUE(done.insert(r.name).second) << r.name;
        if (!r.error.empty()) {
          ++failed;
          EXPECT_EQ(r.termination, "failed");
          EXPECT_EQ(r.error, "bad input");
        }
      });
  EXPECT_EQ(done.size(), 30u);
  EXPECT_EQ(failed, 1);
  // keep_going false: no job is started.
  int started = 0;
  run_pool(
      jobs, 2,
      [&](const Job&) {
        ++started;
        return Row{};
      },
      [](const Row&) {}, [] { return false; });
  EXPECT_EQ(started, 0);
}

TEST(AtlasPool, ASinkThatCannotStoreStopsThePoolAndTheErrorReachesTheCaller) {
  std::vector<Job> jobs;
  for (int i = 0; i < 40; ++i) jobs.push_back({"in" + std::to_string(i), "n" + std::to_string(i)});
  std::atomic<int> ran{0};
  int stored = 0;
  auto runner = [&](const Job& j) {
    ++ran;
    Row r;
    r.input = j.input;
    r.name = j.name;
    return r;
  };
  auto sink = [&](const Row&) {
    if (stored == 5) throw std::runtime_error("a.sqlite: insert: database or disk is full");
    ++stored;
  };
  EXPECT_THROW(run_pool(jobs, 3, runner, sink), std::runtime_error);
  EXPECT_EQ(stored, 5);
  EXPECT_LE(ran.load(), 5 + 1 + 3);  // the failing row and the runs in flight, no more
}

}  // namespace
}  // namespace taut::atlas
