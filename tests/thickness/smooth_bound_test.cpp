#include "taut/thickness/smooth_bound.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "support/shared_data.hpp"
#include "taut/catalog/builtin.hpp"
#include "taut/io/curve_file.hpp"
#include "taut/thickness/thickness.hpp"

namespace taut::thickness {
namespace {

TEST(SmoothBound, RegularPolygonRoundsOutToItsInscribedCircle) {
  for (const int n : {6, 40, 300}) {
    geom::Link link;
    link.components.push_back(geom::regular_polygon(n));
    SmoothBoundOptions options;
    options.accuracy = 1e-10;
    const auto s = smooth_ropelength_bound(link, options);
    EXPECT_TRUE(s.converged);
    EXPECT_GE(s.ropelength, 2 * std::numbers::pi * (1 - 1e-12)) << n;  // an upper bound
    EXPECT_NEAR(s.ropelength, 2 * std::numbers::pi, 1e-8) << n;
  }
}

TEST(SmoothBound, IsAnUpperBoundAndCloseToPolygonalForFineCurves) {
  const auto link = catalog::parametric_trefoil(400);
  const auto poly = measure_thickness(link);
  const auto s = smooth_ropelength_bound(link);
  EXPECT_TRUE(s.converged);
  EXPECT_LE(s.chord_lower, s.chord_sampled * (1 + 1e-12));
  EXPECT_NEAR(s.ropelength / poly.ropelength, 1.0, 5e-3);
  EXPECT_LT(s.length, poly.length);
}

TEST(SmoothBound, OptionsValidate) {
  SmoothBoundOptions o;
  o.accuracy = 0;
  EXPECT_THROW(o.validate(), std::invalid_argument);
}

struct Published {
  const char* file;
  double rop;
};
void PrintTo(const Published& c, std::ostream* os) { *os << c.file; }

class SmoothAtlas : public ::testing::TestWithParam<Published> {};

TEST_P(SmoothAtlas, WithinThreeTenThousandthsOfThePublishedRop) {
  TAUT_REQUIRE_SHARED(path, std::string("tight_cc0/") + GetParam().file);
  const auto s = smooth_ropelength_bound(io::read_curve_file(path));
  EXPECT_TRUE(s.converged);
  EXPECT_NEAR(s.ropelength, GetParam().rop, 3e-4);
}

// Fig. 13 (trefoil, 2400 edges) and Tables 1, 3.
INSTANTIATE_TEST_SUITE_P(TightCc0, SmoothAtlas,
                         ::testing::Values(Published{"3_1.tsv", 32.74352},
                                           Published{"4_1.tsv", 42.0887},
                                           Published{"5_1.tsv", 47.2016},
                                           Published{"2_2_1.tsv", 25.1334}),
                         [](const auto& info) { return test::atlas_label(info.param.file); });

}  // namespace
}  // namespace taut::thickness
