// End-to-end test of `taut mesh`.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <filesystem>

#include "support/cli.hpp"
#include <fstream>
#include <sstream>

namespace {

namespace fs = std::filesystem;

int run(const std::string& args) { return taut::test::run_cli("mesh " + args).code; }

TEST(MeshCli, WritesEachFormatAndRefusesToOverwrite) {
  const fs::path dir = fs::temp_directory_path() / ("taut-meshcli-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  for (const char* ext : {"ply", "obj", "stl"}) {
    const fs::path out = dir / (std::string("t.") + ext);
    ASSERT_EQ(run("builtin:trefoil:60 -o '" + out.string() + "' --sides 8"), 0) << ext;
    EXPECT_GT(fs::file_size(out), 1000u) << ext;
    EXPECT_EQ(run("builtin:trefoil:60 -o '" + out.string() + "'"), 2) << ext;  // exists
  }
  const std::string ply = taut::test::slurp(dir / "t.ply");
  EXPECT_NE(ply.find("element vertex 480\n"), std::string::npos);  // 60 rings of 8
  EXPECT_NE(ply.find("element face 960\n"), std::string::npos);
  EXPECT_EQ(run("builtin:trefoil:60 -o '" + (dir / "t.vect").string() + "'"), 2);  // not a mesh name
  EXPECT_FALSE(fs::exists(dir / "t.vect"));
  // A radius that is no size is refused (it used to fall back on the thickness, or mesh 1e300).
  for (const char* radius : {"-1", "0", "nan", "1e300"}) {
    EXPECT_EQ(run("builtin:trefoil:60 -o '" + (dir / "r.stl").string() + "' --radius " + radius), 2) << radius;
    EXPECT_FALSE(fs::exists(dir / "r.stl")) << radius;
  }
  EXPECT_EQ(run("builtin:trefoil:60 -o '" + (dir / "r.stl").string() + "' --radius 0.2"), 0);
  fs::remove_all(dir);
}

}  // namespace

namespace {

int plot(const std::string& args) { return taut::test::run_cli("plot " + args).code; }

TEST(PlotCli, ContactMapAndCurvaturePlot) {
  const fs::path dir = fs::temp_directory_path() / ("taut-plotcli-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  ASSERT_EQ(plot("contacts builtin:hopf:40 -o '" + (dir / "c.svg").string() + "'"), 0);
  const std::string svg = taut::test::slurp(dir / "c.svg");
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  EXPECT_NE(svg.find("<circle"), std::string::npos);  // the exactly tight Hopf link has struts
  ASSERT_EQ(plot("curvature builtin:trefoil:80 -o '" + (dir / "k.svg").string() + "'"), 0);
  EXPECT_TRUE(fs::exists(dir / "k.svg"));
  EXPECT_EQ(plot("curvature builtin:trefoil:80 -o '" + (dir / "k.svg").string() + "'"), 2);  // exists
  EXPECT_EQ(plot("bananas builtin:trefoil:80 -o '" + (dir / "x.svg").string() + "'"), 2);
  EXPECT_FALSE(fs::exists(dir / "x.svg"));
  EXPECT_EQ(plot("curvature builtin:trefoil:80 -o '" + (dir / "k.png").string() + "'"), 2);  // SVG only
  EXPECT_FALSE(fs::exists(dir / "k.png"));
  fs::remove_all(dir);
}

}  // namespace
