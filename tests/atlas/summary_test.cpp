#include "taut/atlas/summary.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace taut::atlas {
namespace {

namespace fs = std::filesystem;

Row row(const std::string& name, const std::string& type, double rop) {
  Row r;
  r.input = name + ".txt";
  r.name = name;
  r.knot_type = type;
  r.ropelength = rop;
  r.termination = "converged";
  r.type_preserved = true;
  return r;
}

TEST(AtlasSummary, RatiosAgainstThePublishedTableCountKnotsWithinOneAndATenthPercent) {
  const std::vector<Row> rows = {row("a", "3_1 (mirror)", 32.75), row("b", "4_1", 42.5),
                                 row("c", "5_1", 47.2149), row("d", "9_99", 80)};
  const std::map<std::string, Published> published = {
      {"3_1", {32.7437, 0, true}}, {"4_1", {42.0971, 0, true}}, {"5_1", {47.2149, 0, true}}};
  const std::string text = summary_table(rows, "text", published);
  // 3_1: 1.0002 (within 0.1 %), 4_1: 1.0096 (within 1 %), 5_1: 1; 9_99 is not in the table.
  EXPECT_NE(text.find("4 runs; 3 compared with the published table: 3 within 1 %, 2 within 0.1 %"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("1.00957"), std::string::npos) << text;
  const std::string csv = summary_table(rows, "csv", {});
  EXPECT_EQ(
      csv.rfind(
          "name,type,vertices,Rop_p,smooth Rop,residual,steps,CPU s,termination,type preserved\n",
          0),
      0u);
  EXPECT_NE(csv.find("\na,3_1 (mirror),0,32.75000,"), std::string::npos) << csv;
  EXPECT_NE(summary_table(rows, "html", {}).find("<td>4_1</td>"), std::string::npos);
}

TEST(AtlasSummary, AFailedRunShowsItsErrorAndNoNumbers) {
  Row bad;
  bad.input = bad.name = "bad.txt";
  bad.termination = "failed";
  bad.error = "bad.txt:2: expected a coordinate, found 'zero'";
  const std::vector<Row> rows = {row("a", "3_1", 32.75), bad};
  const std::string csv = summary_table(rows, "csv", {});
  EXPECT_NE(csv.find("\nbad.txt,-,-,-,-,-,-,0.0,\"failed: bad.txt:2: expected a coordinate, found 'zero'\",-\n"),
            std::string::npos)
      << csv;
  EXPECT_EQ(csv.find(",NO"), std::string::npos) << "a failed run is not a lost type: " << csv;
  EXPECT_NE(summary_table(rows, "text", {}).find("2 runs (1 failed)"), std::string::npos);
}

TEST(AtlasSummary, PublishedCsvErrorsNameTheLine) {
  const fs::path path =
      fs::temp_directory_path() / ("taut-published-" + std::to_string(::getpid()) + ".csv");
  std::ofstream(path) << "# comment\nknot,rop_p,rop\n3_1,32.7437,32.7435\n4_1,forty-two,42\n";
  try {
    read_published(path.string());
    ADD_FAILURE() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(":4: expected knot,rop_p with a number"),
              std::string::npos)
        << e.what();
  }
  std::ofstream(path) << "knot,rop_p,rop\n3_1,32.7437,32.7435\n";
  EXPECT_DOUBLE_EQ(read_published(path.string()).at("3_1").rop_p, 32.7437);
  EXPECT_DOUBLE_EQ(read_published(path.string()).at("3_1").rop, 32.7435);
  fs::remove(path);
  EXPECT_THROW(read_published(path.string()), std::invalid_argument);
}

// The reference table's layout: a header naming the columns, quoted notes with commas, a second
// name (thistlethwaite) per link, rows that are shown but not counted; the smooth bound is
// compared with the published Rop and "lower" says whether ours is below it.
TEST(AtlasSummary, TheReferenceTableComparesRopPAndTheSmoothBoundAndSkipsDoubtfulRows) {
  const fs::path path =
      fs::temp_directory_path() / ("taut-reference-" + std::to_string(::getpid()) + ".csv");
  std::ofstream(path) << "type,thistlethwaite,components,crossings,rop_p,rop,confidence,note\n"
                         "2^2_1,L2a1,2,2,25.1415,25.1334,exact,\"Hopf link, 8 pi\"\n"
                         "3_1,,1,3,32.7437,32.7436,repaired,\"two copies, combined\"\n"
                         "9_28,,1,9,81.0878,81.1352,exact,\"PAPER-INCONSISTENT: Rop > Rop_p\"\n"
                         "9_29,,1,9,81.9,81.8,doubtful,\n";
  const auto published = read_published(path.string());
  fs::remove(path);
  ASSERT_EQ(published.size(), 5u);  // L2a1 too
  EXPECT_DOUBLE_EQ(published.at("L2a1").rop, 25.1334);
  EXPECT_TRUE(published.at("3_1").counted);
  EXPECT_FALSE(published.at("9_28").counted);
  EXPECT_FALSE(published.at("9_29").counted);
  Row trefoil = row("t", "3_1", 32.7432);
  trefoil.smooth_ropelength = 32.7430;  // below 32.7436
  Row hopf = row("h", "L2a1", 25.2);
  hopf.smooth_ropelength = 25.19;  // 0.22 % above
  Row odd = row("o", "9_28", 81.0);
  odd.smooth_ropelength = 80.9;
  const std::string text = summary_table({trefoil, hopf, odd}, "text", published);
  EXPECT_NE(text.find("2 compared with the published table: 2 within 1 %, 1 within 0.1 %; smooth bound against the "
                      "published Rop (2 rows): 2 within 0.5 %, 1 within 0.1 %, 1 lower; 1 shown, not counted"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("81.0878 (not counted)"), std::string::npos) << text;
  const std::string csv = summary_table({trefoil}, "csv", published);
  EXPECT_NE(csv.find("published Rop,smooth / published Rop,lower"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",32.7436,0.99998,yes"), std::string::npos) << csv;
}

}  // namespace
}  // namespace taut::atlas
