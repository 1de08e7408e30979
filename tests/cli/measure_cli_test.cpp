// End-to-end tests of `taut measure`: output contract, bad input, no files written.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "support/cli.hpp"
#include "support/shared_data.hpp"
#include "taut/io/struts_file.hpp"

namespace {

namespace fs = std::filesystem;

using Result = taut::test::CliResult;
using taut::test::slurp;

class MeasureCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("taut-cli-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "work");
  }
  void TearDown() override { fs::remove_all(dir_); }

  Result run(const std::string& args) { return taut::test::run_cli(args, (dir_ / "work").string()); }

  std::string write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / "work" / name;
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }

  std::vector<std::string> listing() {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_ / "work")) names.push_back(e.path().string());
    std::sort(names.begin(), names.end());
    return names;
  }

  fs::path dir_;
};

TEST(TautCli, AMistypedCommandIsNamedWithTheNearestOne) {
  const Result typo = taut::test::run_cli("measre builtin:trefoil");
  EXPECT_EQ(typo.code, 2);
  EXPECT_NE(typo.err.find("did you mean measure?"), std::string::npos) << typo.err;
  const Result far = taut::test::run_cli("bananas");
  EXPECT_EQ(far.code, 2);
  EXPECT_NE(far.err.find("bananas is not a command"), std::string::npos) << far.err;
  EXPECT_EQ(far.err.find("did you mean"), std::string::npos) << far.err;
}

TEST_F(MeasureCli, JsonHasTheContractFields) {
  const Result r = run("measure builtin:trefoil:200 --json --smooth");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key :
       {"components", "vertices", "length", "thickness", "ropelength", "minrad_min",
        "strut_min_half", "struts", "kinks", "rho_g_min", "smooth_thickness", "smooth_ropelength"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["vertices"], 200);
  EXPECT_NEAR(j["ropelength"].get<double>(),
              j["length"].get<double>() / j["thickness"].get<double>(), 1e-9);
  EXPECT_TRUE(r.err.empty());
}

TEST_F(MeasureCli, ListGivesTheStrutAndKinkSetsAndRhoG) {
  const Result r = run("measure builtin:circle:40 --json --list");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["kink_list"].size(), j["kinks"].get<size_t>());
  EXPECT_EQ(j["strut_list"].size(), j["struts"].get<size_t>());
  EXPECT_EQ(j["kink_list"].size(), 80u);  // every vertex, both sides
  ASSERT_EQ(j["rho_g"].size(), 1u);
  EXPECT_EQ(j["rho_g"][0].size(), 40u);
  EXPECT_NEAR(j["rho_g"][0][3].get<double>(), j["minrad_min"].get<double>(), 1e-12);
}

TEST_F(MeasureCli, TableForAnAtlasFile) {
  TAUT_REQUIRE_SHARED(path, "tight_cc0/4_1.tsv");
  const Result r = run("measure '" + path + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("ropelength (Rop_p)    42.097"), std::string::npos) << r.out;
}

TEST_F(MeasureCli, HelpAndUsageErrors) {
  EXPECT_EQ(run("measure --help").code, 0);
  EXPECT_EQ(run("measure").code, 2);
  EXPECT_EQ(run("measure builtin:trefoil --tau 0.5").code, 2);
}

struct BadCase {
  const char* name;
  const char* text;
  const char* expected;  // fragment of the single error line
};

TEST_F(MeasureCli, BadInputIsExitTwoWithOneLineAndNoFiles) {
  const BadCase cases[] = {
      {"truncated.vect", "VECT\n1 4 0\n-4\n0\n0 0 0\n1 0 0\n", ":6: expected 1 polylines"},
      {"counts.vect", "VECT\n1 5 0\n-4\n0\n0 0 0 1 0 0 1 1 0 0 1 0\n", ":2: the header says"},
      {"nan.vect", "VECT\n1 3 0\n-3\n0\n0 0 0\nnan 0 0\n0 1 0\n", ":6: expected a coordinate"},
      {"inf.tsv", "0 0 0\n1 0 inf\n0 1 0\n", ":2: expected a coordinate"},
      {"garbage.vect", "\x7f\x45\x4c\x46\x02\x01\x01\x00\x00", ":1: expected the 'VECT' header"},
      {"empty.vect", "", ":1: expected the 'VECT' header"},
      {"empty.tsv", "", "expected vertices"},
      {"absurd.vect", "VECT\n1 2000000000 0\n", ":2: expected the number of vertices"},
      {"one.vect", "VECT\n1 1 0\n-1\n0\n0 0 0\n", "at least 3 vertices"},
      {"onevert.tsv", "0 0 0\n", "at least 3 vertices"},
      {"repeat.tsv", "0 0 0\n1 0 0\n1 0 0\n0 1 0\n", "component 0 vertex 2"},
      {"bad.json", "{\"components\": [", ":1: expected valid JSON"},
      {"noext", "0 0 0\n1 0 0\n0 1 0\n", "cannot tell the format"},
  };
  int checked = 0;
  for (const auto& c : cases) {
    const std::string path = write(c.name, c.text);
    const auto before = listing();
    const Result r = run("measure '" + path + "'");
    EXPECT_EQ(r.code, 2) << c.name << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << c.name;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << c.name << ": " << r.err;
    EXPECT_EQ(r.err.rfind(path, 0), 0u) << c.name << ": " << r.err;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << c.name << ": " << r.err;
    EXPECT_EQ(listing(), before) << c.name;
    ++checked;
  }
  EXPECT_EQ(checked, 13);
  const Result missing = run("measure /nonexistent/k.vect");
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.err.find("/nonexistent/k.vect: cannot open"), std::string::npos);
}

TEST_F(MeasureCli, SelfIntersectingCurveIsMeasuredAsThicknessZeroAndSaysSo) {
  // Two components that cross, and a bow tie.
  const std::string crossing =
      write("crossing.tsv", "-1 0 0\n1 0 0\n1 1 0\n-1 1 0\n\n0 -1 0\n0 2 0\n0.5 2 1\n");
  Result r = run("measure --json '" + crossing + "'");
  EXPECT_EQ(r.code, 2);
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["thickness"], 0.0);
  EXPECT_TRUE(j["self_intersecting"].get<bool>());
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find("intersects itself"), std::string::npos) << r.err;
  // Two copies of one triangle: overlapping components.
  const std::string twice = write("twice.tsv", "0 0 0\n1 0 0\n0 1 0\n\n0 0 0\n1 0 0\n0 1 0\n");
  r = run("measure --json '" + twice + "'");
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(nlohmann::json::parse(r.out)["self_intersecting"].get<bool>());
  EXPECT_NE(r.err.find("component 0 edge"), std::string::npos) << r.err;
  const std::string bowtie =
      write("bowtie.vect", "VECT\n1 4 0\n-4\n0\n-1 -1 0 1 1 0 1 -1 0 -1 1 0\n");
  r = run("measure '" + bowtie + "'");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("thickness (Thi_p)     0"), std::string::npos) << r.out;
}

}  // namespace

TEST_F(MeasureCli, DashReadsTheCurveFromStandardInput) {
  const std::string tsv = write("t.tsv", "0 0 0\n2 0 0\n2 2 0\n0 2 0.5\n");
  const Result piped = run("measure - --json < " + tsv);
  ASSERT_EQ(piped.code, 0) << piped.err;
  const Result direct = run("measure t.tsv --json");
  ASSERT_EQ(direct.code, 0) << direct.err;
  EXPECT_EQ(nlohmann::json::parse(piped.out)["ropelength"], nlohmann::json::parse(direct.out)["ropelength"]);
  const Result bad = run("measure - < " + write("bad.tsv", "0 0 0\n1 x 0\n"));
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("<stdin>:2:"), std::string::npos) << bad.err;
}

TEST_F(MeasureCli, ColoursOfAnOddCountAreAWarningNotAnError) {
  write("plc.vect", "VECT\n1 4 2\n-4\n2\n0 0 0 2 0 0 2 2 0 0 2 0.5\n1 0 0 1 0 1 0 1\n");
  const Result r = run("measure plc.vect --json");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["vertices"], 4);
  EXPECT_NE(r.err.find("warning: plc.vect:4: polyline 0 has 2 colours for 4 vertices"), std::string::npos) << r.err;
}

TEST_F(MeasureCli, PlotsTheContactMapOfAStrutFile) {
  ASSERT_EQ(run("tighten builtin:trefoil:48 -o run --max-steps 20").code, 0);
  const Result r = run("plot contacts run/final.vect --struts run/final.struts -o map.svg");
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string svg = slurp(dir_ / "work" / "map.svg");
  const auto struts = taut::io::read_struts(slurp(dir_ / "work" / "run" / "final.struts"), "final.struts");
  EXPECT_NE(svg.find(std::to_string(struts.struts.size()) + " struts"), std::string::npos) << svg.substr(0, 400);
  // A strut file of another curve is refused, and nothing is written.
  const Result other = run("plot contacts builtin:trefoil:12 --struts run/final.struts -o other.svg");
  EXPECT_EQ(other.code, 2);
  EXPECT_NE(other.err.find("run/final.struts"), std::string::npos) << other.err;
  EXPECT_FALSE(fs::exists(dir_ / "work" / "other.svg"));
}

TEST_F(MeasureCli, SeveralInputsGiveOneRowOrOneJsonLineEach) {
  const Result r = run("measure trefoil:90 torus:2,5 builtin:hopf --json");
  ASSERT_EQ(r.code, 0) << r.err;
  std::istringstream lines(r.out);
  std::vector<nlohmann::json> rows;
  for (std::string line; std::getline(lines, line);) rows.push_back(nlohmann::json::parse(line));
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0]["input"], "trefoil:90");
  EXPECT_EQ(rows[0]["vertices"], 90);
  EXPECT_EQ(rows[2]["components"], 2);
  // A bad input among good ones: reported, skipped, exit code 2.
  const Result table = run("measure trefoil:90 missing.vect torus:2,5");
  EXPECT_EQ(table.code, 2);
  EXPECT_NE(table.err.find("missing.vect"), std::string::npos) << table.err;
  EXPECT_NE(table.out.find("trefoil:90"), std::string::npos) << table.out;
  EXPECT_NE(table.out.find("torus:2,5"), std::string::npos) << table.out;
}

TEST_F(MeasureCli, EveryCommandTakesTheSameCurveNames) {
  setenv("TAUT_SHARED", taut::test::shared_dir().c_str(), 1);
  const bool names = !taut::test::shared_data("knot_atlas_gpl/PD4Knots.m").empty();
  std::vector<std::string> specs = {"trefoil:60", "dt:4 6 2", "pd:[[1,5,2,4],[3,1,4,6],[5,3,6,2]]"};
  if (names) specs.push_back("7_4");
  for (const auto& spec : specs) {
    const std::string q = "'" + spec + "'";
    EXPECT_EQ(run("measure " + q).code, 0) << spec;
    EXPECT_EQ(run("identify " + q).code, 0) << spec;
    EXPECT_EQ(run("make " + q + " -o made.vect --force").code, 0) << spec;
    EXPECT_EQ(run("plot contacts " + q + " -o c.svg --force").code, 0) << spec;
  }
  const Result identified = run("identify 'dt:4 6 2' --json");
  EXPECT_NE(identified.out.find("\"3_1\""), std::string::npos) << identified.out;
}
