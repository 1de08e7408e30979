// End-to-end test of `taut mesh`.

#include <gtest/gtest.h>

#include <cstdlib>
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
  EXPECT_EQ(plot("curvature builtin:trefoil:80 -o '" + (dir / "k.gif").string() + "'"), 2);  // no such format
  EXPECT_FALSE(fs::exists(dir / "k.gif"));
  fs::remove_all(dir);
}

// Figures for papers: the format from the extension. The PDF is one that poppler renders
// (pdftoppm, when installed), the PNG a real PNG of 300 dpi.
TEST(PlotCli, PdfAndPngFiguresAreRendered) {
  const fs::path dir = fs::temp_directory_path() / ("taut-plotfig-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  ASSERT_EQ(plot("contacts builtin:trefoil:120 -o '" + (dir / "c.pdf").string() + "'"), 0);
  const std::string pdf = taut::test::slurp(dir / "c.pdf");
  EXPECT_EQ(pdf.rfind("%PDF-", 0), 0u);
  if (std::system("command -v pdftoppm > /dev/null 2>&1") == 0) {
    const std::string render = "pdftoppm -png -r 50 '" + (dir / "c.pdf").string() + "' '" + (dir / "page").string() + "'";
    EXPECT_EQ(std::system(render.c_str()), 0);
    bool page = false;
    for (const auto& e : fs::directory_iterator(dir)) page = page || (e.path().filename().string().rfind("page", 0) == 0 && fs::file_size(e.path()) > 1000);
    EXPECT_TRUE(page) << "pdftoppm wrote no page";
  }
  ASSERT_EQ(plot("curvature builtin:trefoil:120 -o '" + (dir / "k.png").string() + "'"), 0);
  const std::string png = taut::test::slurp(dir / "k.png");
  ASSERT_GT(png.size(), 24u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  const auto be32 = [&](size_t at) {
    return (static_cast<unsigned char>(png[at]) << 24) | (static_cast<unsigned char>(png[at + 1]) << 16) |
           (static_cast<unsigned char>(png[at + 2]) << 8) | static_cast<unsigned char>(png[at + 3]);
  };
  EXPECT_GT(be32(16), 1000u);  // width in pixels at 300 dpi (the SVG is several inches wide)
  EXPECT_GT(be32(20), 300u);
  fs::remove_all(dir);
}

}  // namespace
