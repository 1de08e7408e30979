// End-to-end tests of `taut identify`: the JSON contract, PD input, bad input.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "support/cli.hpp"
#include "support/shared_data.hpp"

namespace {

namespace fs = std::filesystem;

using Result = taut::test::CliResult;

class IdentifyCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("taut-identify-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  Result run(const std::string& args) { return taut::test::run_cli("identify " + args, "", 120); }
  std::string write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }
  fs::path dir_;
};

TEST_F(IdentifyCli, JsonHasTheContractFields) {
  const Result r = run("'pd:[[1,5,2,4],[3,1,4,6],[5,3,6,2]]' --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"components", "crossings", "type", "candidates", "mirror", "alexander", "homfly",
                          "linking_numbers", "determinant", "jones", "pd"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["type"], "3_1");
  EXPECT_EQ(j["mirror"], true);
  EXPECT_EQ(j["crossings"], 3);
  EXPECT_EQ(j["alexander"], "t^-1 - 1 + t");
  EXPECT_EQ(j["candidates"], nlohmann::json::array({"3_1"}));
}

TEST_F(IdentifyCli, SplitDiagramsAreIdentifiedNotCrashedOn) {
  // Two separate Hopf links, and a trefoil beside a Hopf link: libhomfly alone died with SIGSEGV.
  for (const char* pd : {"pd:[[1,3,2,4],[4,2,3,1],[5,7,6,8],[8,6,7,5]]",
                         "pd:[[1,5,2,4],[3,1,4,6],[5,3,6,2],[7,9,8,10],[10,8,9,7]]"}) {
    const Result r = run(std::string("'") + pd + "' --json");
    ASSERT_EQ(r.code, 0) << pd << ": " << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_FALSE(j["homfly"].is_null()) << pd;
    EXPECT_FALSE(j["jones"].is_null()) << pd;
  }
}

TEST_F(IdentifyCli, CurvesAndPdFiles) {
  Result r = run("builtin:hopf:30 --json");
  ASSERT_EQ(r.code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["type"], "2^2_1");
  EXPECT_EQ(j["components"], 2);
  EXPECT_EQ(j["linking_numbers"].size(), 1u);
  const std::string pd = write("knot.pd", "PD[X[4, 2, 5, 1], X[8, 6, 1, 5], X[6, 3, 7, 4], X[2, 7, 3, 8]]\n");
  r = run("'" + pd + "' --json");
  ASSERT_EQ(r.code, 0) << r.err;
  j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["type"], "4_1");
  EXPECT_TRUE(j["mirror"].is_null());
  r = run("builtin:trefoil");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("3_1"), std::string::npos);
}

TEST_F(IdentifyCli, BadInputExitsTwoWithAReason) {
  Result r = run("'pd:[[1,5,2,4],[3,1,4,6],[5,3,6]]'");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("crossing 3: expected 4 edge labels"), std::string::npos) << r.err;
  const std::string odd = write("odd.tsv", "0 3 1 4 -1\n2 5 3 0 -1\n4 1 5 7 -1\n");
  r = run("'" + odd + "'");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find(":2: crossing 2"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("exactly twice"), std::string::npos) << r.err;
  r = run("'PD[X[4, 2, 5, 1], X[8, 6, 1, 5], X[6, 3, 7, 4], X[2, 8, 3, 7]]'");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("not planar"), std::string::npos) << r.err;
  // Two squares sharing an edge: the strands intersect.
  const std::string bad = write("touch.tsv", "0 0 0\n1 0 0\n1 1 0\n0 1 0\n\n1 0 0\n2 0 0\n2 1 0\n1 1 0\n");
  r = run("'" + bad + "'");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("intersect"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
}

TEST_F(IdentifyCli, HardUnknotFromAPdFile) {
  TAUT_REQUIRE_SHARED(path, "hard_unknots_mit/Culprit.tsv");
  const Result r = run("'" + path + "' --json");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["type"], "0_1");
}

}  // namespace

// A 2-vertex open curve is a straight arc: an unknot to identify (it is no intersection), and
// nothing to tighten (said so, not "repeats vertex 0").
TEST_F(IdentifyCli, ASingleEdgeIsAnUnknotAndNothingToTighten) {
  const std::string file = write("edge.vect", "VECT\n1 2 0\n2\n0\n0 0 0 1 0 0\n");
  const Result r = run("'" + file + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("0_1"), std::string::npos) << r.out;
  const Result t = taut::test::run_cli("tighten '" + file + "' -o '" + (dir_ / "run").string() + "'");
  EXPECT_EQ(t.code, 2);
  EXPECT_NE(t.err.find("single edge (2 vertices)"), std::string::npos) << t.err;
  EXPECT_FALSE(fs::exists(dir_ / "run"));
}
