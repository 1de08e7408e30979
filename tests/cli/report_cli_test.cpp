#include <gtest/gtest.h>

#include <filesystem>

#include "support/cli.hpp"
#include "support/temp_dir.hpp"

namespace taut::test {
namespace {

namespace fs = std::filesystem;

TEST(ReportCli, TightenWithReportWritesFramesAndTheReport) {
  const fs::path dir = fresh_dir("report-cli-tighten");
  const CliResult r = run_cli(
      "tighten builtin:trefoil:60 --max-steps 40 --report -o '" + dir.string() + "'", "", 120);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir / "frames.json"));
  ASSERT_TRUE(fs::exists(dir / "report.html"));
  EXPECT_NE(r.out.find("report: " + (dir / "report.html").string()), std::string::npos) << r.out;
  const std::string html = slurp(dir / "report.html");
  EXPECT_NE(html.find("taut tighten: builtin:trefoil:60"), std::string::npos);
  // `taut report` refuses to replace a file without --force and leaves it as it was.
  const CliResult again = run_cli("report '" + dir.string() + "'");
  EXPECT_EQ(again.code, 2);
  EXPECT_EQ(slurp(dir / "report.html"), html);
  EXPECT_EQ(run_cli("report '" + dir.string() + "' --force").code, 0);
  // --force on the run itself accepts its own frames.json and report.html.
  EXPECT_EQ(
      run_cli("tighten builtin:trefoil:60 --max-steps 5 --force -o '" + dir.string() + "'", "", 120)
          .code,
      0);
  fs::remove_all(dir);
}

TEST(ReportCli, NotARunDirectoryIsExitTwoAndWritesNothing) {
  const fs::path dir = fresh_dir("report-cli-empty");
  fs::create_directories(dir);
  const CliResult r =
      run_cli("report '" + dir.string() + "' -o '" + (dir / "r.html").string() + "'");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("log.csv"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "r.html"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace taut::test
