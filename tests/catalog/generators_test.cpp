#include "taut/catalog/generators.hpp"

#include <gtest/gtest.h>

#include <cstdlib>

#include <vector>

#include <tuple>

#include "taut/catalog/builtin.hpp"
#include "taut/topology/isotopy.hpp"
#include "taut/topology/identify.hpp"

namespace taut::catalog {
namespace {

// Torus knots and links are the types knot theory says they are (identified from the curves).
TEST(Generators, TorusKnotsAndLinksAreTheirTypes) {
  const std::vector<std::pair<std::string, std::string>> cases{
      {"torus:2,3", "3_1"},   {"torus:2,5", "5_1"},   {"torus:2,7", "7_1"}, {"torus:3,4", "8_19"},
      {"torus:3,5", "10_124"}, {"torus:2,4", "4^2_1"}, {"torus:2,6", "L6a3"}, {"torus:3,3", "L6n1"}};
  for (const auto& [spec, type] : cases) {
    const auto id = topology::identify(builtin_curve(spec));
    EXPECT_EQ(id.type, type) << spec << ": " << topology::describe(id);
  }
  const auto link = torus_link(2, 4, 50);
  ASSERT_EQ(link.component_count(), 2);
  EXPECT_EQ(std::abs(topology::identify(link).linking_numbers.at(0)), 2);  // T(2,2k): lk = k
  EXPECT_EQ(torus_link(3, 6, 20).component_count(), 3);
}

TEST(Generators, TorusCurvesLieOnTheTorus) {
  const auto t = torus_link(3, 7, 120);
  for (int i = 0; i < 120; ++i) {
    const geom::Vec3 p = t.components[0].vertex(i);
    const double rho = std::hypot(p.x(), p.y());
    EXPECT_NEAR(std::hypot(rho - 2, p.z()), 1.0, 1e-12);
  }
}

TEST(Generators, LissajousKnotsAreKnotsAndBadParametersAreRefused) {
  const auto k = lissajous_knot({3, 2, 7}, {0.1, 0.7, 0.0}, 480);
  EXPECT_EQ(k.vertex_count(), 480);
  const auto id = topology::identify(k);  // throws if the curve met itself
  EXPECT_EQ(id.components, 1);
  EXPECT_GT(id.crossings, 0);
  EXPECT_NE(id.type, "0_1");
  EXPECT_THROW(lissajous_knot({2, 4, 5}, {0, 0, 0}, 100), std::invalid_argument);
  EXPECT_THROW(torus_link(1, 3, 100), std::invalid_argument);
  EXPECT_THROW(builtin_curve("torus:2"), std::invalid_argument);
  EXPECT_THROW(builtin_curve("torus:2,x"), std::invalid_argument);
  EXPECT_THROW(builtin_curve("lissajous:3,2,7:2"), std::invalid_argument);
  EXPECT_EQ(builtin_curve("lissajous:3,2,5,1.5,0.2,0:300").vertex_count(), 300);
  EXPECT_EQ(builtin_curve("unknot").vertex_count(), 100);
}

// Each ring links its neighbours once and no other ring: lk(i, j) = +-1 for |i - j| = 1 (and for
// the necklace's first and last), 0 otherwise; the curves keep a clearance.
TEST(Generators, ChainsAndNecklacesLinkEachRingWithItsNeighboursOnly) {
  int compared = 0;
  for (const auto& [name, rings, closed] : std::vector<std::tuple<std::string, int, bool>>{
           {"chain", 2, false}, {"chain", 6, false}, {"necklace", 5, true}, {"necklace", 8, true}}) {
    const geom::Link link = builtin_curve(name + ":" + std::to_string(rings));
    ASSERT_EQ(link.component_count(), rings);
    EXPECT_GT(topology::clearance(link), 0.05) << name;
    const auto lk = topology::identify(link).linking_numbers;
    ASSERT_EQ(lk.size(), static_cast<size_t>(rings * (rings - 1) / 2));
    size_t k = 0;
    for (int i = 0; i < rings; ++i)
      for (int j = i + 1; j < rings; ++j, ++k) {
        const bool neighbours = j == i + 1 || (closed && i == 0 && j == rings - 1);
        EXPECT_EQ(std::abs(lk[k]), neighbours ? 1 : 0) << name << rings << " lk(" << i << "," << j << ")";
        ++compared;
      }
  }
  EXPECT_EQ(compared, 1 + 15 + 10 + 28);
  EXPECT_THROW(builtin_curve("necklace:4"), std::invalid_argument);
  EXPECT_THROW(builtin_curve("chain:1"), std::invalid_argument);
  EXPECT_THROW(builtin_curve("chain:x"), std::invalid_argument);
  EXPECT_EQ(builtin_curve("chain:3:25").vertex_count(), 75);
}

}  // namespace
}  // namespace taut::catalog
