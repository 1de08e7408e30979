#include "taut/catalog/builtin.hpp"

#include <gtest/gtest.h>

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

TEST(Builtin, TrefoilMatchesTheStartFileFormula) {
  const auto t = parametric_trefoil(150);
  EXPECT_NEAR(t.components[0].vertices(0, 1), -1.0, 1e-15);
  EXPECT_NEAR(t.components[0].vertices(1, 0), 0.209231340394, 1e-12);
}

}  // namespace
}  // namespace taut::catalog
