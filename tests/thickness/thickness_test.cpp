#include "taut/thickness/thickness.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "support/random_curves.hpp"
#include "support/shared_data.hpp"
#include "taut/catalog/builtin.hpp"
#include "taut/io/curve_file.hpp"
#include "taut/thickness/minrad.hpp"

namespace taut::thickness {
namespace {

geom::Link polygon(int n) {
  geom::Link link;
  link.components.push_back(geom::regular_polygon(n));
  return link;
}

// Rop_p of the polygon exactly as stored (double vertices), in extended precision.
long double stored_polygon_ropelength(const geom::Component& c) {
  using L = long double;
  const int n = c.vertex_count();
  L length = 0, minrad = 1e300L;
  for (int i = 0; i < n; ++i) {
    L a[3], b[3];
    for (int d = 0; d < 3; ++d) {
      a[d] = L(c.vertices((i + n - 1) % n, d)) - L(c.vertices(i, d));
      b[d] = L(c.vertices((i + 1) % n, d)) - L(c.vertices(i, d));
    }
    const L u = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    const L w = std::sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]);
    const L cr = std::abs(a[0] * b[1] - a[1] * b[0]);  // planar polygon
    minrad = std::min(minrad, std::min(u, w) * (u * w - (a[0] * b[0] + a[1] * b[1])) / (2 * cr));
    length += w;
  }
  return length / minrad;
}

TEST(Thickness, RegularPolygonRopelengthIsTwoNTanPiOverN) {
  ThicknessOptions options;
  options.rho_g = false;
  int checked = 0;
  for (int n = 3; n <= 1000; ++n) {
    const auto link = polygon(n);
    const auto r = measure_thickness(link, options);
    const double expected = 2 * n * std::tan(std::numbers::pi / n);
    // Our arithmetic adds less than 1e-12 to the polygon as stored.
    const long double stored = stored_polygon_ropelength(link.components[0]);
    ASSERT_NEAR(r.ropelength / double(stored), 1.0, 1e-12) << "n = " << n;
    // Storing cos and sin in doubles moves each turning angle by ~2^-53 / edge, a relative
    // change of ~2^-53 n^2 / (2 pi^2): above 1e-12 from n ~ 400 (measured: 6.5e-12 at n = 943).
    const double stored_tolerance = std::max(1e-12, 0x1p-53 * n * n / 10);
    ASSERT_NEAR(r.ropelength / expected, 1.0, stored_tolerance) << "n = " << n;
    if (n <= 300) ASSERT_NEAR(r.ropelength / expected, 1.0, 1e-12) << "n = " << n;
    ++checked;
  }
  EXPECT_EQ(checked, 998);
}

// Ropelength is scale-free over the whole range of sizes taut accepts; beyond it a curve is
// refused (a trefoil scaled by 1e100 measured 22.46 with no struts, by 1e-160 "repeats vertex 0").
TEST(Thickness, RopelengthIsTheSameAtEveryAcceptedScaleAndOtherScalesAreRefused) {
  const geom::Link base = catalog::builtin_curve("trefoil:120");
  const auto reference = measure_thickness(base);
  int compared = 0;
  for (const double scale : {1e-29, 1e-20, 1e-8, 1e8, 1e20, 1e29}) {
    geom::Link scaled = base;
    for (auto& c : scaled.components) c.vertices *= scale;
    ASSERT_NO_THROW(geom::validate_link(scaled)) << scale;
    const auto r = measure_thickness(scaled);
    EXPECT_NEAR(r.ropelength, reference.ropelength, 1e-9 * reference.ropelength) << scale;
    EXPECT_EQ(r.struts.size(), reference.struts.size()) << scale;
    ++compared;
  }
  EXPECT_EQ(compared, 6);
  for (const double scale : {1e-40, 1e-100, 1e-160, 1e40, 1e100, 1e300}) {
    geom::Link scaled = base;
    for (auto& c : scaled.components) c.vertices *= scale;
    EXPECT_THROW(geom::validate_link(scaled), std::invalid_argument) << scale;
  }
}

TEST(Thickness, FinelySampledCircleTendsToTwoPi) {
  // rho_G of a round curve needs every vertex pair (all point-tangent radii are equal), so it
  // is checked on a smaller circle.
  ThicknessOptions no_rho_g;
  no_rho_g.rho_g = false;
  const auto fine = measure_thickness(polygon(20000), no_rho_g);
  EXPECT_NEAR(fine.ropelength, 2 * std::numbers::pi, 1e-7);
  const auto r = measure_thickness(polygon(1500));
  EXPECT_NEAR(r.ropelength, 2 * std::numbers::pi, 1e-5);
  EXPECT_NEAR(r.rho_g_min, r.minrad_min, 1e-12);
}

TEST(Thickness, SelfIntersectionIsThicknessZeroAndNamed) {
  const auto r = measure_thickness(test::bowtie());
  ASSERT_TRUE(r.self_intersection.has_value());
  EXPECT_EQ(r.thickness, 0.0);
  EXPECT_TRUE(std::isinf(r.ropelength));
  EXPECT_NEAR(r.self_intersection->point.norm(), 0.0, 1e-15);
}

TEST(Thickness, TwoFarCirclesAreSetByCurvature) {
  geom::Link link;
  link.components.push_back(geom::regular_polygon(64));
  link.components.push_back(geom::regular_polygon(64));
  link.components[1].vertices.col(0).array() += 10;
  const auto r = measure_thickness(link);
  EXPECT_DOUBLE_EQ(r.thickness, r.minrad_min);
  EXPECT_FALSE(r.self_intersection.has_value());
  EXPECT_EQ(r.kinks.size(), 2u * 2 * 64);  // every vertex, both sides, is a kink
}

TEST(Thickness, KinkToleranceWidensTheKinkSetOnly) {
  // An ellipse with semi-axes 2 and 1: MinRad runs from about 0.5 (ends of the major axis) to 4.
  geom::Link link;
  const int n = 200;
  link.components.push_back(geom::regular_polygon(n));
  link.components[0].vertices.col(0) *= 2;
  ThicknessOptions narrow;
  const auto r = measure_thickness(link, narrow);
  ASSERT_DOUBLE_EQ(r.thickness, r.minrad_min);
  ThicknessOptions wide;
  wide.kink_tolerance = 0.5;
  const auto w = measure_thickness(link, wide);
  // Expected: every vertex side with MinRad within 50 % of the thickness, counted directly.
  const auto& c = link.components[0];
  size_t expected = 0;
  for (int i = 0; i < n; ++i) {
    const Vec3 prev = c.vertex((i + n - 1) % n), v = c.vertex(i), next = c.vertex((i + 1) % n);
    expected += minrad_plus(prev, v, next) <= 1.5 * r.thickness;
    expected += minrad_minus(prev, v, next) <= 1.5 * r.thickness;
  }
  EXPECT_GT(expected, 10 * r.kinks.size());  // the test compares two different sets
  EXPECT_EQ(w.kinks.size(), expected);
  EXPECT_EQ(w.struts.size(), r.struts.size());
  EXPECT_DOUBLE_EQ(w.thickness, r.thickness);
  ThicknessOptions bad;
  bad.kink_tolerance = 1.5;
  EXPECT_THROW(bad.validate(), std::invalid_argument);
}

TEST(Thickness, OptionsValidateNamesTheField) {
  ThicknessOptions o;
  o.tau = 0.5;
  try {
    o.validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("tau"), std::string::npos);
  }
  EXPECT_NE(ThicknessOptions{}.to_string().find("tolerance="), std::string::npos);
}

TEST(Thickness, VbGapFollowsTheta) {
  // theta(1, l) = 2 atan(l / 2); l = 2 tan(pi/8) gives theta = pi/4 and a gap of 4.
  EXPECT_EQ(vb_gap(1.0, 2 * std::tan(std::numbers::pi / 8), 1.0), 4);
  EXPECT_EQ(vb_gap_from_turning(polygon(12)), 6);
}

struct AtlasCase {
  const char* file;
  double ropelength;
};
void PrintTo(const AtlasCase& c, std::ostream* os) { *os << c.file; }

class AtlasFiles : public ::testing::TestWithParam<AtlasCase> {};

TEST_P(AtlasFiles, RopelengthMatchesPublishedToOneInTenThousandths) {
  TAUT_REQUIRE_SHARED(path, std::string("tight_cc0/") + GetParam().file);
  const auto r = measure_thickness(io::read_curve_file(path));
  EXPECT_NEAR(r.ropelength / GetParam().ropelength, 1.0, 1e-5);
  // The atlas configurations satisfy Cor. 2.8: CThi and Thi_p agree.
  EXPECT_NEAR(r.constraint_thickness, r.thickness, 1e-12);
  EXPECT_GT(r.struts.size(), 0u);
  EXPECT_GE(r.rho_g_min, r.thickness * (1 - 1e-9));
}

INSTANTIATE_TEST_SUITE_P(TightCc0, AtlasFiles,
                         ::testing::Values(AtlasCase{"3_1.tsv", 32.74367},
                                           AtlasCase{"4_1.tsv", 42.09703},
                                           AtlasCase{"5_1.tsv", 47.21489},
                                           AtlasCase{"2_2_1.tsv", 25.14142}),
                         [](const auto& info) { return test::atlas_label(info.param.file); });

TEST(Thickness, ParametricTrefoilStartIsLoose) {
  // The parametric trefoil start curve is far from tight: Rop_p well above 32.74.
  const auto r = measure_thickness(catalog::parametric_trefoil(150));
  EXPECT_GT(r.ropelength, 40.0);
  EXPECT_FALSE(r.self_intersection.has_value());
}

}  // namespace
}  // namespace taut::thickness
