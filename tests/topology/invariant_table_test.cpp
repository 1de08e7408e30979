#include "taut/topology/invariant_table.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "support/shared_data.hpp"
#include "taut/io/parse_error.hpp"
#include "taut/topology/table_build.hpp"

namespace taut::topology {
namespace {

TEST(InvariantTable, BuiltinTableHasEveryType) {
  const auto& t = InvariantTable::builtin();
  int knots = 0, link_rows = 0;
  for (const auto& e : t.entries) (e.components == 1 ? knots : link_rows)++;
  EXPECT_EQ(knots, 250);  // 0_1 and the 249 prime knots up to 10 crossings
  EXPECT_GT(link_rows, 1424);
  EXPECT_EQ(InvariantTable::parse(t.to_tsv(), "roundtrip").to_tsv(), t.to_tsv());
  EXPECT_EQ(rolfsen_link_name("L6a4"), "6^3_2");
  EXPECT_EQ(rolfsen_link_name("L7a1"), "");
}

TEST(InvariantTable, MalformedTableIsRejected) {
  EXPECT_THROW(InvariantTable::parse("bad header\n", "x"), io::ParseError);
  const std::string header =
      "name\talias\tcomponents\tcrossings\torientation\thomfly\talexander\tdeterminant\tlinking\n";
  try {
    InvariantTable::parse(header + "3_1\t-\t1\n", "x.tsv");
    FAIL();
  } catch (const io::ParseError& e) {
    EXPECT_EQ(e.line(), 2);
  }
}

TEST(InvariantTable, MathematicaJonesPolynomials) {
  EXPECT_EQ(parse_mathematica_polynomial("-q^(-4) + q^(-3) + q^(-1)").to_string("q", 2), "-q^-4 + q^-3 + q^-1");
  EXPECT_EQ(parse_mathematica_polynomial("-(1/Sqrt[q]) + Sqrt[q] - 3*q^(3/2) + 2/q^3").to_string("q", 2),
            "2*q^-3 - q^(-1/2) + q^(1/2) - 3*q^(3/2)");
  EXPECT_THROW(parse_mathematica_polynomial("q^(1/3)"), std::invalid_argument);
}

// The committed table is exactly what the reference data regenerates (and every check passes).
TEST(InvariantTable, RegeneratingFromTheSharedDataGivesTheCommittedTable) {
  TAUT_REQUIRE_SHARED(atlas, "knot_atlas_gpl/PD4Knots.m");
  TableBuildReport report;
  const InvariantTable table = build_invariant_table(test::shared_dir() + "/data", report);
  EXPECT_TRUE(report.problems.empty()) << report.problems.front();
  EXPECT_EQ(report.knots, 250);
  EXPECT_EQ(report.links, 1424);
  EXPECT_EQ(report.jones_checked, 1674);
  EXPECT_EQ(report.knotinfo_checked, 249);
  EXPECT_EQ(report.curves_checked, 253);
  EXPECT_EQ(table.to_tsv(), InvariantTable::builtin().to_tsv());
  std::ifstream in(TAUT_SOURCE_DIR "/data/invariants.tsv");
  std::stringstream committed;
  committed << in.rdbuf();
  EXPECT_EQ(table.to_tsv(), committed.str());
}

}  // namespace
}  // namespace taut::topology
