#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "support/cli.hpp"

namespace taut::test {
namespace {

namespace fs = std::filesystem;

fs::path fresh(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("taut-inflate-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

TEST(InflateCli, TrefoilWritesTheRunDirectory) {
  const fs::path dir = fresh("trefoil");
  const CliResult r = run_cli("inflate trefoil --elements 40 --max-outer 3 --report -o '" + dir.string() + "'", "", 300);
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f : {"final.vect", "final.json", "log.csv", "f.csv", "summary.json", "frames.json", "report.html"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  // The report has the player's frames (the start and outer iterations 0-3) and the rho_G and f plots.
  const std::string html = slurp(dir / "report.html");
  EXPECT_NE(html.find("rho_G along the curve"), std::string::npos);
  EXPECT_NE(html.find("the penalty weight f along the curve"), std::string::npos);
  EXPECT_EQ(nlohmann::json::parse(slurp(dir / "frames.json"))["frames"].size(), 5u);
  const auto s = nlohmann::json::parse(slurp(dir / "summary.json"));
  for (const char* key : {"ropelength_initial", "ropelength_final", "rho_g_min", "rho_g_spread", "outer_iterations",
                          "inner_iterations", "wall_seconds", "termination"})
    EXPECT_TRUE(s.contains(key)) << key;
  EXPECT_LT(s["ropelength_final"].get<double>(), s["ropelength_initial"].get<double>());
  EXPECT_EQ(s["outer_iterations"], 3);
  EXPECT_EQ(s["type_initial"], "3_1");
  EXPECT_EQ(s["type_final"], "3_1");
  EXPECT_EQ(s["type_preserved"], true);
  EXPECT_NE(r.out.find("type 3_1 -> 3_1 (invariants preserved)"), std::string::npos) << r.out;
  const std::string log = slurp(dir / "log.csv");
  EXPECT_EQ(log.rfind("outer_iteration,inner_iterations,ropelength,rho_g_min,rho_g_spread,gamma\n", 0), 0u);
  EXPECT_EQ(std::count(log.begin(), log.end(), '\n'), 5);  // header, iteration 0, three outer iterations
  const std::string f = slurp(dir / "f.csv");
  EXPECT_EQ(std::count(f.begin(), f.end(), '\n'), 81);  // header and 80 nodes
  // The run's plots: convergence from log.csv, rho_G and f along the curve from f.csv.
  for (const char* kind : {"convergence", "rho", "f"}) {
    const fs::path svg = dir / (std::string(kind) + ".svg");
    const CliResult p = run_cli(std::string("plot ") + kind + " '" + dir.string() + "' -o '" + svg.string() + "'");
    EXPECT_EQ(p.code, 0) << kind << ": " << p.err;
    EXPECT_NE(slurp(svg).find("<path class=\"curve\""), std::string::npos) << kind;
  }
  const CliResult missing = run_cli("plot convergence '" + (dir / "nowhere").string() + "' -o '" + (dir / "x.svg").string() + "'");
  EXPECT_EQ(missing.code, 2);
  EXPECT_FALSE(fs::exists(dir / "x.svg"));
  fs::remove_all(dir);
}

TEST(InflateCli, ThenTightenHandsTheCurveToTheTightener) {
  const fs::path dir = fresh("tighten");
  const CliResult r = run_cli("inflate trefoil --elements 60 --max-outer 2 --then-tighten --tighten-vertices 60 -o '" +
                              dir.string() + "'", "", 300);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir / "inflated.vect"));
  EXPECT_TRUE(fs::exists(dir / "tighten" / "final.vect"));
  const auto s = nlohmann::json::parse(slurp(dir / "summary.json"));
  ASSERT_TRUE(s.contains("ropelength_tightened"));
  // A 60-gon trefoil tightens to about 33 (the smooth ideal is 32.74).
  EXPECT_LT(s["ropelength_tightened"].get<double>(), 33.6);
  EXPECT_GT(s["ropelength_tightened"].get<double>(), 32.7);
  fs::remove_all(dir);
}

TEST(InflateCli, BadInputIsExitTwo) {
  const fs::path dir = fresh("bad");
  for (const std::string& args : {std::string("builtin:no-such-knot"), std::string("trefoil --eta nan"),
                                  std::string("trefoil --elements 2"), std::string("trefoil --tolerance 1"),
                                  std::string("trefoil --phase 1"), std::string("trefoil --phase -0.1"),
                                  std::string("builtin:3_1 --phase 0.5")}) {
    const CliResult r = run_cli("inflate " + args + " -o '" + dir.string() + "'");
    EXPECT_EQ(r.code, 2) << args << "\n" << r.err;
    EXPECT_FALSE(r.err.empty()) << args;
    EXPECT_FALSE(fs::exists(dir)) << args;
  }
}

}  // namespace
}  // namespace taut::test
