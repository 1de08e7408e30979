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
  const std::map<std::string, double> published = {
      {"3_1", 32.7437}, {"4_1", 42.0971}, {"5_1", 47.2149}};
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
  EXPECT_DOUBLE_EQ(read_published(path.string()).at("3_1"), 32.7437);
  fs::remove(path);
  EXPECT_THROW(read_published(path.string()), std::invalid_argument);
}

}  // namespace
}  // namespace taut::atlas
