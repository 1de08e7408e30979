#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "support/cli.hpp"

namespace taut::test {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("taut-adsorb-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

TEST(AdsorbCli, SceneWritesTheRunDirectory) {
  const fs::path dir = fresh_dir("scene");
  const CliResult r = run_cli("adsorb --scene equipotential --elements 80 -o '" + dir.string() + "'", "", 300);
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f : {"final.vect", "final.json", "log.csv", "summary.json"}) EXPECT_TRUE(fs::exists(dir / f)) << f;
  const auto summary = nlohmann::json::parse(slurp(dir / "summary.json"));
  for (const char* key : {"B_inf", "C_inf", "iterations_step1", "iterations_step2", "bending_energy",
                          "proximity_energy", "min_self_distance", "rho_g_min", "thickness", "wall_seconds",
                          "termination", "hard_contact", "contact_after_penalty", "iterations_step2_hard"})
    EXPECT_TRUE(summary.contains(key)) << key;
  // Either stop rule: the energy stalled, or Walker's β < β_min.
  EXPECT_TRUE(summary["termination"] == "converged" || summary["termination"] == "step_too_small") << summary["termination"];
  EXPECT_LE(summary["C_inf"].get<double>(), summary["paper"]["C_inf"].get<double>());
  const auto p2 = nlohmann::json::parse(slurp(dir / "final.json"));
  EXPECT_EQ(p2["format"], "taut-p2-curve");
  EXPECT_EQ(p2["nodes"].size(), 160u);
  const std::string log = slurp(dir / "log.csv");
  EXPECT_EQ(log.rfind("stage,iteration,bending,proximity,attraction,B_inf,C_inf,step,zeta\n", 0), 0u);
  // A second run into the same directory is refused and leaves it alone; --force replaces it.
  const std::string before = slurp(dir / "summary.json");
  const CliResult again = run_cli("adsorb --scene equipotential --elements 40 -o '" + dir.string() + "'");
  EXPECT_EQ(again.code, 2);
  EXPECT_NE(again.err.find("not empty"), std::string::npos) << again.err;
  EXPECT_EQ(slurp(dir / "summary.json"), before);
  fs::remove_all(dir);
}

// A run folder that cannot be made fails before the work (it aborted with 134 after it).
TEST(AdsorbCli, AndInflateFailBeforeTheRunWhereTheFolderCannotBeMade) {
  const fs::path file = fs::temp_directory_path() / ("taut-adsorb-file-" + std::to_string(::getpid()));
  std::ofstream(file) << "not a folder\n";
  for (const std::string command : {"adsorb --scene tennis-ball", "inflate trefoil"}) {
    const CliResult r = run_cli(command + " -o '" + (file / "run").string() + "'", "", 60);
    EXPECT_EQ(r.code, 1) << command << ": " << r.err;
    EXPECT_NE(r.err.find("cannot create the run directory"), std::string::npos) << r.err;
  }
  fs::remove(file);
}

// A disk that fills up while the results are written (a small tmpfs, as root): a clear error,
// exit code 1, and no half-written file under a final name or left as a temporary.
TEST(AdsorbCli, AndInflateOnAFullDiskFailClearlyAndLeaveNoHalfFile) {
  const fs::path mnt = fresh_dir("full");
  fs::create_directories(mnt);
  if (std::system(("mount -t tmpfs -o size=64k tmpfs '" + mnt.string() + "' 2> /dev/null").c_str()) != 0)
    GTEST_SKIP() << "cannot mount a small tmpfs here (needs root)";
  const std::vector<std::pair<std::string, std::string>> runs = {
      {"adsorb --scene equipotential --elements 40 --max-iterations 400", "adsorb"},
      {"inflate trefoil --elements 40 --max-outer 3", "inflate"}};
  for (const auto& [command, name] : runs) {
    const fs::path dir = mnt / name;
    std::ofstream(mnt / "filler") << std::string(32 * 1024, 'x');  // 32 KiB left: less than either run writes
    const CliResult r = run_cli(command + " -o '" + dir.string() + "'", "", 300);
    EXPECT_EQ(r.code, 1) << command << ": " << r.err;
    EXPECT_NE(r.err.find("disk full"), std::string::npos) << command << ": " << r.err;
    if (!fs::exists(dir)) continue;
    for (const auto& e : fs::directory_iterator(dir)) {
      const std::string file = e.path().filename().string();
      EXPECT_FALSE(file.ends_with(".tmp-taut")) << command << ": " << file;
      if (file.ends_with(".json")) EXPECT_NO_THROW((void)nlohmann::json::parse(slurp(e.path()))) << file;
    }
    fs::remove_all(dir);
    fs::remove(mnt / "filler");
  }
  std::system(("umount '" + mnt.string() + "'").c_str());
  fs::remove_all(mnt);
}

TEST(AdsorbCli, GeneralFormWithAnExpressionSurface) {
  const fs::path dir = fresh_dir("expr");
  const CliResult r = run_cli("adsorb --surface 'expr:x^2+y^2+z^2-1.69' --curve "
                              "'param:1.2*cos(2*pi*t);1.2*sin(2*pi*t);0.6*sin(4*pi*t)' --elements 60 "
                              "--thickness 0.2 --eta 100 -o '" + dir.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto summary = nlohmann::json::parse(slurp(dir / "summary.json"));
  EXPECT_EQ(summary["elements"], 60);
  EXPECT_TRUE(summary["closed"].get<bool>());
  EXPECT_LT(summary["C_inf"].get<double>(), 1e-8);
  // A closed curve is identified before and after (an unknot here), as taut tighten does.
  EXPECT_EQ(summary["type_initial"], "0_1");
  EXPECT_EQ(summary["type_final"], "0_1");
  EXPECT_EQ(summary["type_preserved"], true);
  EXPECT_NE(r.out.find("type 0_1 -> 0_1 (invariants preserved)"), std::string::npos) << r.out;
  EXPECT_NE(summary["options"].get<std::string>().find("exact_bending_gradient=true"), std::string::npos);
  EXPECT_NE(summary["options"].get<std::string>().find("isotopy_samples=0"), std::string::npos);
  // The final P2 curve can start another run (here with Walker's bending sensitivity alone, the
  // penalty alone and the isotopy check).
  const fs::path dir2 = fresh_dir("expr2");
  const CliResult again = run_cli("adsorb --surface sphere:1.3 --curve '" + (dir / "final.json").string() +
                                  "' --walker-bending --soft-contact --isotopy-check -o '" + dir2.string() + "'");
  ASSERT_EQ(again.code, 0) << again.err;
  const auto summary2 = nlohmann::json::parse(slurp(dir2 / "summary.json"));
  EXPECT_NE(summary2["options"].get<std::string>().find("exact_bending_gradient=false"), std::string::npos);
  EXPECT_NE(summary2["options"].get<std::string>().find("isotopy_samples=4"), std::string::npos);
  EXPECT_EQ(summary2["hard_contact"], false);
  EXPECT_EQ(summary2["type_preserved"], true);
  EXPECT_LT(summary2["C_inf"].get<double>(), 1e-8);
  fs::remove_all(dir);
  fs::remove_all(dir2);
}

TEST(AdsorbCli, BadInputIsExitTwoAndWritesNothing) {
  const fs::path dir = fresh_dir("bad");
  struct Case {
    std::string args, message;
  };
  const Case cases[] = {
      {"--surface cylinder --curve builtin:trefoil", "unknown surface"},
      {"--surface sphere:1 --curve builtin:trefoil --eta nan", "eta"},
      {"--surface sphere:1 --curve builtin:trefoil --thickness inf", "thickness"},
      {"--surface 'expr:x^^2' --curve builtin:trefoil", "expression"},
      {"--surface sphere:0.2,60,0,0 --curve builtin:trefoil --elements 30 --eta-phi 0", "not near the surface"},
      {"--scene no-such-scene", "unknown scene"},
      {"--surface sphere:1", "go together"},
      {"--surface sphere:1 --curve 'param:cos(t);sin(t)'", "param:X;Y;Z"},
      {"--scene tennis-ball --soft-contact --contact-after-penalty", "excludes"},
      {"--scene sphere-coil --guard-contact 1.5", "--guard-contact"},
      {"--scene sphere-coil --pre-beta-max 1e-9", "--beta-min"},
  };
  for (const Case& c : cases) {
    const CliResult r = run_cli("adsorb " + c.args + " -o '" + dir.string() + "'", "", 300);
    EXPECT_EQ(r.code, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_FALSE(fs::exists(dir)) << c.args;
  }
  // A malformed curve file: FILE:LINE.
  const fs::path bad = fs::temp_directory_path() / ("taut-adsorb-bad-" + std::to_string(::getpid()) + ".vect");
  { std::ofstream(bad) << "VECT\n1 3 0\n3\n0\n0 0 0\n1 0\n"; }
  const CliResult r = run_cli("adsorb --surface sphere:1 --curve '" + bad.string() + "' -o '" + dir.string() + "'");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find(bad.string() + ":"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir));
  fs::remove(bad);
}

}  // namespace
}  // namespace taut::test
