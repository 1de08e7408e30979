// The atlas as shipped data: a row made ready to ship, the folder written and merged, bad tables
// refused; and the repository's own data/atlas re-measured, every curve identified as itself.

#include "taut/atlas/shipped.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "support/shared_data.hpp"
#include "support/temp_dir.hpp"
#include "taut/catalog/builtin.hpp"
#include "taut/catalog/curve_spec.hpp"
#include "taut/atlas/settings.hpp"
#include "taut/io/curve_file.hpp"
#include "taut/io/parse_error.hpp"
#include "taut/thickness/smooth_bound.hpp"
#include "taut/thickness/thickness.hpp"
#include "taut/topology/identify.hpp"

namespace taut::atlas {
namespace {

namespace fs = std::filesystem;

Row trefoil_row() {
  Row r;
  r.input = r.name = "3_1";
  r.settings = RunSettings{}.key();
  r.knot_type = "3_1";
  r.residual = 1e-4;
  r.steps = 10;
  r.cpu_seconds = 1.5;
  r.termination = "converged";
  r.type_preserved = true;
  r.rundir = "runs/3_1";
  r.machine = "test machine";
  r.finished_at = "2026-12-25 12:00:00";
  return r;
}

TEST(ShippedAtlas, ARowIsShippedAtThicknessOneHalfAndMeasuredFromItsFile) {
  geom::Link curve = catalog::builtin_curve("trefoil:120");
  for (auto& c : curve.components) c.vertices *= 3.7;  // any scale: Rop_p does not change
  const double rop = thickness::measure_thickness(curve).ropelength;
  const ShippedCurve s = ship(trefoil_row(), curve);
  const geom::Link back = io::read_vect(s.vect, "shipped");
  const auto m = thickness::measure_thickness(back);
  EXPECT_NEAR(m.thickness, 0.5, 1e-10);
  EXPECT_NEAR(s.row.rop_p, rop, 1e-9 * rop);
  EXPECT_NEAR(s.row.rop_p, m.ropelength, 1e-12 * rop);
  EXPECT_EQ(s.row.struts, static_cast<int>(m.struts.size()));
  EXPECT_NEAR(s.row.smooth_rop, thickness::smooth_ropelength_bound(back).ropelength, 1e-9 * rop);
  EXPECT_GT(s.row.smooth_rop, 0.9 * rop);
  EXPECT_EQ(s.row.type, "3_1");
  EXPECT_EQ(s.row.vertices, 120);
  EXPECT_EQ(s.row.curve, "curves/3_1.vect");
  EXPECT_EQ(s.row.command, command_of("3_1", RunSettings{}));
  EXPECT_LT(s.vect.size(), 120u * 3 * 16 + 200);  // 12 digits, not 17
  Row failed = trefoil_row();
  failed.termination = "failed";
  failed.error = "boom";
  EXPECT_THROW(ship(failed, curve), std::invalid_argument);
}

TEST(ShippedAtlas, TheFolderIsMergedByNameAndReadBack) {
  const fs::path dir = test::fresh_dir("shipped-merge");
  const geom::Link trefoil = catalog::builtin_curve("trefoil:60");
  Row hopf = trefoil_row();
  hopf.input = hopf.name = "2^2_1";
  write_shipped(dir.string(), {ship(trefoil_row(), trefoil)});
  write_shipped(dir.string(), {ship(hopf, catalog::builtin_curve("hopf:40"))});
  auto rows = read_shipped(dir.string());
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].name, "2^2_1");
  EXPECT_EQ(rows[0].components, 2);
  EXPECT_EQ(rows[1].name, "3_1");
  EXPECT_EQ(rows[1].settings, RunSettings{}.key());  // quoted commas and all
  EXPECT_EQ(rows[1].command, command_of("3_1", RunSettings{}));
  EXPECT_TRUE(fs::exists(dir / "curves" / "3_1.vect"));
  // Shipped again with another curve: replaced, not added.
  write_shipped(dir.string(), {ship(trefoil_row(), catalog::builtin_curve("trefoil:90"))});
  rows = read_shipped(dir.string());
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1].vertices, 90);
  const Row r = row_of_shipped(rows[1]);
  EXPECT_EQ(r.input, "3_1");
  EXPECT_EQ(r.ropelength, rows[1].rop_p);
  EXPECT_TRUE(r.rundir.empty());
  EXPECT_TRUE(needs_no_rerun(r));
  fs::remove_all(dir);
}

TEST(ShippedAtlas, AMalformedTableIsRefusedWithItsLine) {
  const fs::path dir = test::fresh_dir("shipped-bad");
  write_shipped(dir.string(), {ship(trefoil_row(), catalog::builtin_curve("trefoil:60"))});
  std::ofstream(dir / "atlas.csv", std::ios::app) << "4_1,4_1,4_1,one,2\n";
  try {
    read_shipped(dir.string());
    ADD_FAILURE() << "expected a ParseError";
  } catch (const io::ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("atlas.csv:3:"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_shipped((dir / "nowhere").string()), io::ParseError);
  fs::remove_all(dir);
}

// The repository's shipped atlas stays true: every curve measured again gives its row's figures,
// and it is the type its row names (the same invariants as the table's drawing of that name).
TEST(ShippedAtlas, EveryShippedCurveIsMeasuredAgainAndIsTheTypeOfItsName) {
  const fs::path dir = fs::path(TAUT_SOURCE_DIR) / "data" / "atlas";
  if (!fs::exists(dir / "atlas.csv")) GTEST_SKIP() << dir << ": no shipped atlas";
  const auto rows = read_shipped(dir.string());
  ASSERT_FALSE(rows.empty());
  // The names are drawn from the reference data's codes: without it, the figures only.
  const bool names = fs::exists(fs::path(test::shared_dir()) / "data" / "knot_atlas_gpl");
  if (names) setenv("TAUT_SHARED", fs::absolute(test::shared_dir()).c_str(), 1);
  int compared = 0, named = 0;
  for (const auto& row : rows) {
    SCOPED_TRACE(row.name);
    const geom::Link curve = io::read_curve_file((dir / row.curve).string());
    const ShippedRow m = measure_shipped(curve);
    EXPECT_EQ(m.vertices, row.vertices);
    EXPECT_EQ(m.components, row.components);
    EXPECT_NEAR(m.rop_p, row.rop_p, 1e-6 * row.rop_p);
    EXPECT_NEAR(m.smooth_rop, row.smooth_rop, 1e-6 * row.smooth_rop);
    EXPECT_EQ(m.struts, row.struts);
    EXPECT_EQ(m.kinks, row.kinks);
    EXPECT_EQ(m.type, row.type);
    EXPECT_TRUE(row.type_preserved);
    EXPECT_GE(row.smooth_rop, row.rop_p * 0.99);
    ++compared;
    if (!names) continue;
    EXPECT_TRUE(topology::same_type(topology::identify(curve), topology::identify(catalog::curve_of_spec(row.input))));
    ++named;
  }
  EXPECT_EQ(compared, static_cast<int>(rows.size()));
  if (!names) GTEST_SKIP() << "figures of " << compared << " rows compared; no reference data at " << test::shared_dir()
                           << " to draw their names from";
  EXPECT_EQ(named, compared);
}

}  // namespace
}  // namespace taut::atlas
