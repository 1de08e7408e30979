#include "taut/catalog/diagram_curve.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "support/shared_data.hpp"
#include "taut/io/curve_file.hpp"
#include "taut/thickness/thickness.hpp"
#include "taut/topology/identify.hpp"

namespace taut::catalog {
namespace {

std::string type_of(const geom::Link& link) {
  const auto id = topology::identify(link);
  const std::string d = topology::describe(id);
  return d.substr(
      0, d.find(' '));  // "3_1 (mirror)" is a 3_1: DT codes define knots up to mirror image
}

TEST(DiagramCurve, DtCodesOfTheIssueGiveThickCurvesOfTheirTypes) {
  // DT codes as KnotInfo lists them.
  const std::vector<std::pair<std::string, std::string>> knots = {
      {"3_1", "4 6 2"},
      {"4_1", "4 6 8 2"},
      {"5_2", "4 8 10 2 6"},
      {"6_1", "4 8 12 10 2 6"},
      {"7_4", "6 10 12 14 4 2 8"},
      {"8_18", "6 8 10 12 14 16 2 4"},
      {"9_20", "4 10 14 16 2 18 8 6 12"},
      {"10_123", "8 10 12 14 16 18 20 2 4 6"},
      {"8_19", "[4; 8; -12; 2; -14; -16; -6; -10]"},  // non-alternating
  };
  for (const auto& [name, dt] : knots) {
    const geom::Link link = curve_from_pd(pd_from_dt(parse_dt_code(dt)));
    ASSERT_EQ(link.component_count(), 1) << name;
    EXPECT_EQ(type_of(link), name) << dt;
    EXPECT_GT(thickness::measure_thickness(link).thickness, 0) << name;
  }
}

TEST(DiagramCurve, PdCodesOfAKnotAndALink) {
  const geom::Link trefoil =
      curve_from_pd(topology::parse_pd_code("pd:[[1,5,2,4],[3,1,4,6],[5,3,6,2]]", "t"));
  EXPECT_EQ(type_of(trefoil), "3_1");
  const geom::Link hopf = curve_from_pd(topology::parse_pd_code("pd:[[4,1,3,2],[2,3,1,4]]", "h"));
  EXPECT_EQ(hopf.component_count(), 2);
  EXPECT_EQ(type_of(hopf), "2^2_1");
}

TEST(DiagramCurve, BadCodesAreRefused) {
  EXPECT_THROW(parse_dt_code("4 six 2"), std::invalid_argument);
  EXPECT_THROW(parse_dt_code(""), std::invalid_argument);
  EXPECT_THROW(pd_from_dt({4, 6, 3}), std::invalid_argument);  // 3 is odd
  EXPECT_THROW(pd_from_dt({4, 4, 2}), std::invalid_argument);  // 4 twice
  EXPECT_THROW(pd_from_dt({4, 2}), std::invalid_argument);     // fewer than 3 crossings
  // {2, 4, 6} is realizable: three kinks, the unknot.
  EXPECT_EQ(type_of(curve_from_pd(pd_from_dt({2, 4, 6}))), "0_1");
}

TEST(DiagramCurve, EveryKnotInfoDtCodeUpToTenCrossings) {
  const std::filesystem::path csv =
      std::filesystem::path(test::shared_dir()) / "data/knotinfo_subset/knotinfo_le10.csv";
  if (!std::filesystem::exists(csv))
    GTEST_SKIP() << csv << " is absent (set TAUT_SHARED to the shared folder)";
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  int checked = 0, named = 0;
  while (std::getline(in, line)) {
    // Name,Alternating,DT Name,DT Rank,DT Notation,...: the DT notation is the 5th field, "[4; 6;
    // 2]".
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    if (cells.size() < 5 || cells[0] == "0_1") continue;
    const geom::Link link = curve_from_pd(pd_from_dt(parse_dt_code(cells[4])), 8);
    const auto id = topology::identify(link);
    // Knots the invariants cannot tell apart are listed as candidates; the right one must be among
    // them.
    const std::string d = topology::describe(id);
    EXPECT_NE(d.find(cells[0]), std::string::npos)
        << cells[0] << " from " << cells[4] << " gave " << d;
    named += d.substr(0, d.find(' ')) == cells[0];
    ++checked;
  }
  EXPECT_EQ(checked, 249);
  EXPECT_GE(named, 240);
}

TEST(DiagramCurve, RedrawingEveryMinimalStickKnotKeepsItsType) {
  const std::filesystem::path dir =
      std::filesystem::path(test::shared_dir()) / "data/stick_knots_mit/mseq_knots_le10";
  if (!std::filesystem::exists(dir))
    GTEST_SKIP() << dir << " is absent (set TAUT_SHARED to the shared folder)";
  int checked = 0;
  double ropelength_sum = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".txt") continue;
    const geom::Link stick = io::read_curve_file(entry.path().string());
    const geom::Link redrawn = redraw_from_diagram(stick, 3);  // as the atlas draws its starts
    EXPECT_TRUE(topology::same_type(topology::identify(stick), topology::identify(redrawn)))
        << entry.path();
    ropelength_sum += thickness::measure_thickness(redrawn).ropelength;
    ++checked;
  }
  EXPECT_EQ(checked, 249);
  EXPECT_LT(ropelength_sum / checked,
            1000);  // 625 when measured: a start the tightener can work from
}

}  // namespace
}  // namespace taut::catalog
