#include "taut/atlas/pool.hpp"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace taut::atlas
