#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <set>

#include "taut/atlas/jobs.hpp"
#include "taut/atlas/pool.hpp"
#include "taut/atlas/store.hpp"

namespace taut::atlas {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("taut-atlas-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

TEST(AtlasJobs, FoldersFilesAndCatalogNamesInOrderWithUniqueNames) {
  const fs::path dir = fresh_dir("jobs");
  fs::create_directories(dir / "a");
  fs::create_directories(dir / "b");
  for (const char* f : {"a/3_1.txt", "a/4_1.vect", "a/notes.md", "b/3_1.tsv"})
    std::ofstream(dir / f) << "x\n";
  const auto jobs =
      expand_inputs({(dir / "a").string(), (dir / "b" / "3_1.tsv").string(), "builtin:trefoil:60",
                     "torus:3,4", (dir / "a" / "3_1.txt").string()});
  ASSERT_EQ(jobs.size(), 5u);  // notes.md is not a curve file; the repeated file counts once
  EXPECT_EQ(jobs[0].name, "3_1");
  EXPECT_EQ(jobs[1].name, "4_1");
  EXPECT_EQ(jobs[2].name, "3_1-2");  // the other folder's 3_1
  EXPECT_EQ(jobs[3].name, "builtin_trefoil_60");
  EXPECT_EQ(jobs[4].input, "torus:3,4");
  EXPECT_THROW(expand_inputs({(dir / "nowhere").string()}), std::invalid_argument);
  fs::remove_all(dir);
}

TEST(AtlasStore, OneRowPerInputAndSettingsThatSurvivesReopening) {
  const fs::path dir = fresh_dir("store");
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
