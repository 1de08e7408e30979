#include "taut/geom/link.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace taut::geom {
namespace {

TEST(Link, CountsEdgesOfOpenAndClosedComponents) {
  Link link;
  link.components.push_back(regular_polygon(5));
  Component open = regular_polygon(4);
  open.closed = false;
  link.components.push_back(open);
  EXPECT_EQ(link.vertex_count(), 9);
  EXPECT_EQ(link.edge_count(), 8);
  EXPECT_EQ(link.components[0].edge_end(4), 0);
}

TEST(Link, RegularPolygonLength) {
  Link link;
  link.components.push_back(regular_polygon(6, 2.0));
  EXPECT_NEAR(link.length(), 12.0, 1e-12);  // hexagon side = circumradius
}

TEST(Link, ValidateRejectsShortComponentsNaNAndRepeatedVertices) {
  Link link;
  link.components.push_back(regular_polygon(3));
  EXPECT_NO_THROW(validate_link(link));
  link.components[0].vertices.conservativeResize(2, 3);
  EXPECT_THROW(validate_link(link), std::invalid_argument);
  link.components[0] = regular_polygon(4);
  link.components[0].vertices(2, 1) = std::nan("");
  EXPECT_THROW(validate_link(link), std::invalid_argument);
  link.components[0] = regular_polygon(4);
  link.components[0].vertices.row(2) = link.components[0].vertices.row(1);
  try {
    validate_link(link);
    FAIL() << "expected a zero-length edge error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("component 0 vertex 2"), std::string::npos) << e.what();
  }
  EXPECT_THROW(validate_link(Link{}), std::invalid_argument);
}

}  // namespace
}  // namespace taut::geom
