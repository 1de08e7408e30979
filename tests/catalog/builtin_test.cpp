#include "taut/catalog/builtin.hpp"

#include <gtest/gtest.h>

#include "taut/topology/identify.hpp"

namespace taut::catalog {
namespace {

TEST(Builtin, NamesAndCounts) {
  EXPECT_EQ(builtin_curve("trefoil").vertex_count(), 300);
  EXPECT_EQ(builtin_curve("trefoil:150").vertex_count(), 150);
  EXPECT_EQ(builtin_curve("circle:7").vertex_count(), 7);
  EXPECT_THROW(builtin_curve("trefoil:2"), std::invalid_argument);
  EXPECT_THROW(builtin_curve("trefoil:x"), std::invalid_argument);
  EXPECT_THROW(builtin_curve("square"), std::invalid_argument);
}

TEST(Builtin, HopfLinkIsTwoCirclesThroughEachOthersCentres) {
  const auto tight = builtin_curve("hopf:64");
  ASSERT_EQ(tight.component_count(), 2);
  EXPECT_EQ(tight.components[1].vertex_count(), 64);
  // Component 1 passes through the centre of component 0 and vice versa.
  EXPECT_NEAR(tight.components[1].vertices.rowwise().norm().minCoeff(), 0.0, 1e-12);
  EXPECT_NEAR(tight.components[0].vertices(0, 0), 1.0, 1e-15);
  const auto loose = builtin_curve("hopf-loose");
  EXPECT_EQ(loose.vertex_count(), 200);
  EXPECT_NEAR(loose.components[0].vertices.row(0).norm(), 1.1, 1e-15);
  EXPECT_THROW(hopf_link(10, -1), std::invalid_argument);
}

TEST(Builtin, TrefoilMatchesTheStartFileFormula) {
  const auto t = parametric_trefoil(150);
  EXPECT_NEAR(t.components[0].vertices(0, 1), -1.0, 1e-15);
  EXPECT_NEAR(t.components[0].vertices(1, 0), 0.209231340394, 1e-12);
}

TEST(Builtin, BorromeanRingsAreThreeOrthogonalEllipsesOfTypeL6a4) {
  const auto b = builtin_curve("borromean:48");
  ASSERT_EQ(b.component_count(), 3);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(b.components[k].vertex_count(), 48);
    // Ellipse k lies in the plane of axes k, k+1: its third coordinate vanishes.
    EXPECT_EQ(b.components[k].vertices.col((k + 2) % 3).cwiseAbs().maxCoeff(), 0.0);
    EXPECT_DOUBLE_EQ(b.components[k].vertices(0, k), 2.0);
  }
  const auto id = topology::identify(b);
  EXPECT_EQ(id.type, "6^3_2");
  EXPECT_EQ(id.linking_numbers, (std::vector<int>{0, 0, 0}));
  EXPECT_EQ(builtin_curve("borromean").vertex_count(), 390);
}

}  // namespace
}  // namespace taut::catalog
