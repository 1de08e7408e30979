#include "taut/atlas/jobs.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "support/shared_data.hpp"
#include "support/temp_dir.hpp"

namespace taut::atlas {
namespace {

namespace fs = std::filesystem;

TEST(AtlasJobs, FoldersFilesAndCatalogNamesInOrderWithUniqueNames) {
  const fs::path dir = test::fresh_dir("atlas-jobs");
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

// The paper's atlas: every prime knot to 10 crossings (249) and every prime link to 9 (130).
TEST(AtlasJobs, TheTableSelectionNamesThePapersRows) {
  TAUT_REQUIRE_SHARED(table, "reference_values/ashton2011_ropelength.csv");
  const auto all = table_selection("knots<=10,links<=9", table);
  EXPECT_EQ(all.size(), 379u);
  EXPECT_EQ(table_selection("all", table).size(), 379u);
  const auto knots = table_selection("knots", table);
  EXPECT_EQ(knots.size(), 249u);
  EXPECT_EQ(knots.front(), "3_1");
  const auto small = table_selection("links<5", table);  // 2^2_1, 4^2_1
  EXPECT_EQ(small, (std::vector<std::string>{"2^2_1", "4^2_1"}));
  EXPECT_THROW(table_selection("knots<=ten", table), std::invalid_argument);
  EXPECT_THROW(table_selection("tangles", table), std::invalid_argument);
  EXPECT_THROW(table_selection("knots", table + ".missing"), std::invalid_argument);
}

}  // namespace
}  // namespace taut::atlas
