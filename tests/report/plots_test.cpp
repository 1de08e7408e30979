#include "taut/report/plots.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "support/shared_data.hpp"
#include "taut/catalog/builtin.hpp"
#include "taut/io/curve_file.hpp"

namespace taut::report {
namespace {

namespace fs = std::filesystem;

TEST(ReportPlots, KinkedRegionsCountRunsAroundTheLoop) {
  const geom::Link link = catalog::builtin_curve("circle:12");
  thickness::ThicknessReport r;
  // Vertices 11, 0, 1 form one region across the seam; 5, 6 another; 9 a third.
  for (int v : {11, 0, 1, 5, 6, 9}) r.kinks.push_back({0, v, 1, 0.5});
  EXPECT_EQ(kinked_regions(link, r), 3);
  r.kinks.clear();
  EXPECT_EQ(kinked_regions(link, r), 0);
  for (int v = 0; v < 12; ++v) r.kinks.push_back({0, v, 1, 0.5});
  EXPECT_EQ(kinked_regions(link, r), 1);
}

TEST(ReportPlots, TheCc0TrefoilHasSixKinkedRegionsAndAThreeFoldContactMap) {
  const fs::path file = fs::path(test::shared_dir()) / "data/tight_cc0/3_1.tsv";
  if (!fs::exists(file))
    GTEST_SKIP() << file << " is absent (set TAUT_SHARED to the shared folder)";
  const geom::Link link = io::read_curve_file(file.string());
  const auto r = thickness::measure_thickness(link);
  // Ashton et al. Fig. 13: six kinked regions along the tight trefoil.
  EXPECT_EQ(kinked_regions(link, r), 6);
  // Three-fold symmetry of the contact map: shifting both arc-length positions by a third of
  // the length maps the strut set onto itself (to the resolution of the polygon).
  const double length = link.length();
  std::vector<std::array<double, 2>> marks;
  std::vector<double> edge_start{0};
  const auto& c = link.components[0];
  for (int e = 0; e < c.edge_count(); ++e)
    edge_start.push_back(edge_start.back() + (c.vertex(c.edge_end(e)) - c.vertex(e)).norm());
  for (const auto& s : r.struts) {
    const double a =
        (edge_start[s.edge_a] + s.s * (edge_start[s.edge_a + 1] - edge_start[s.edge_a])) / length;
    const double b =
        (edge_start[s.edge_b] + s.t * (edge_start[s.edge_b + 1] - edge_start[s.edge_b])) / length;
    marks.push_back({a, b});
  }
  ASSERT_GT(marks.size(), 1000u);
  auto near_some_mark = [&](double a, double b) {
    for (const auto& m : marks) {
      for (const auto& [x, y] : {std::pair{m[0], m[1]}, std::pair{m[1], m[0]}}) {
        const double dx = std::abs(std::remainder(x - a, 1.0)),
                     dy = std::abs(std::remainder(y - b, 1.0));
        if (dx < 0.01 && dy < 0.01) return true;
      }
    }
    return false;
  };
  int matched = 0, checked = 0;
  for (size_t i = 0; i < marks.size(); i += 37, ++checked)
    matched += near_some_mark(marks[i][0] + 1.0 / 3, marks[i][1] + 1.0 / 3);
  EXPECT_GT(checked, 100);
  EXPECT_GE(matched, 0.95 * checked) << matched << " of " << checked;
  EXPECT_NE(curvature_plot("3_1", link, r).find("6 kinked regions"), std::string::npos);
}

TEST(ReportPlots, RunKindAndCsvErrorsNameTheFile) {
  const fs::path dir =
      fs::temp_directory_path() / ("taut-plots-test-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  EXPECT_THROW(run_kind(dir.string()), std::invalid_argument);
  std::ofstream(dir / "log.csv")
      << "stage,iteration,bending,proximity,attraction,B_inf,C_inf,step,zeta\n"
      << "1,1,3.0,0.1,0,1e-3,1e-2,0.01,1\n2,1,2.5,0.1,0,1e-9,x,0.01,1\n";
  EXPECT_EQ(run_kind(dir.string()), RunKind::adsorb);
  try {
    run_plots(dir.string());
    ADD_FAILURE() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("log.csv:3: expected a number in column 'C_inf'"),
              std::string::npos)
        << e.what();
  }
  std::ofstream(dir / "log.csv")
      << "stage,iteration,bending,proximity,attraction,B_inf,C_inf,step,zeta\n"
      << "1,1,3.0,0.1,0,1e-3,1e-2,0.01,1\n2,1,2.5,0.1,0,1e-9,1e-10,0.01,1\n";
  const auto svgs = run_plots(dir.string());
  ASSERT_EQ(svgs.size(), 2u);
  EXPECT_NE(svgs[1].find("1e-10"), std::string::npos);  // the log axis reaches the last decade
  EXPECT_NE(svgs[1].find("||C||"), std::string::npos);  // legend
  std::ofstream(dir / "log.csv") << "what,ever\n1,2\n";
  EXPECT_THROW(run_kind(dir.string()), std::invalid_argument);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace taut::report
