// End-to-end tests of `taut make`.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "support/cli.hpp"
#include "taut/io/curve_file.hpp"
#include "taut/topology/identify.hpp"

namespace {

namespace fs = std::filesystem;

int run(const std::string& args, std::string* out = nullptr, std::string* err = nullptr) {
  const auto r = taut::test::run_cli("make " + args);
  if (out) *out = r.out;
  if (err) *err = r.err;
  return r.code;
}

TEST(MakeCli, WritesTheCurveOfItsTypeAndRefusesToOverwrite) {
  const fs::path dir = fs::temp_directory_path() / ("taut-make-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string file = (dir / "t34.vect").string();
  std::string out, err;
  ASSERT_EQ(run("torus:3,4 -o '" + file + "'", &out, &err), 0) << err;
  EXPECT_NE(out.find("8_19"), std::string::npos) << out;
  EXPECT_EQ(taut::topology::identify(taut::io::read_curve_file(file)).type, "8_19");
  EXPECT_EQ(run("torus:3,4 -o '" + file + "'", nullptr, &err), 2);
  EXPECT_NE(err.find("refusing to overwrite"), std::string::npos) << err;
  ASSERT_EQ(run("trefoil -o '" + file + "' --vertices 64 --force"), 0);
  EXPECT_EQ(taut::io::read_curve_file(file).vertex_count(), 64);
  EXPECT_EQ(run("'pd:[[1,5,2]]' -o '" + (dir / "x.vect").string() + "'", nullptr, &err), 2);
  EXPECT_NE(err.find("pd code: crossing 1: expected 4 edge labels"), std::string::npos) << err;
  EXPECT_EQ(run("'dt:4 6 3' -o '" + (dir / "x.vect").string() + "'", nullptr, &err), 2);
  EXPECT_NE(err.find("permutation of the even numbers"), std::string::npos) << err;
  EXPECT_EQ(run("torus:2,4.5 -o '" + (dir / "y.vect").string() + "'", nullptr, &err), 2);
  EXPECT_FALSE(fs::exists(dir / "x.vect"));
  EXPECT_FALSE(fs::exists(dir / "y.vect"));
  fs::remove_all(dir);
}

TEST(MakeCli, DiagramCodesGiveCurvesThatIdentifyAndTighten) {
  const fs::path dir = fs::temp_directory_path() / ("taut-make-dt-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::string out, err;
  ASSERT_EQ(run("'dt:4 8 10 2 6' -o '" + (dir / "5_2.vect").string() + "'", &out, &err), 0) << err;
  EXPECT_NE(out.find("5_2"), std::string::npos) << out;
  ASSERT_EQ(run("'pd:[[4,1,3,2],[2,3,1,4]]' -o '" + (dir / "hopf.vect").string() + "'", &out, &err),
            0)
      << err;
  EXPECT_NE(out.find("2^2_1, 2 components"), std::string::npos) << out;
  const auto t = taut::test::run_cli("tighten '" + (dir / "5_2.vect").string() +
                                         "' --max-steps 400 -o '" + (dir / "run").string() + "'",
                                     "", 120);
  ASSERT_EQ(t.code, 0) << t.err;
  EXPECT_NE(t.out.find("(invariants preserved)"), std::string::npos) << t.out;
  fs::remove_all(dir);
}

}  // namespace
