#include "taut/tighten/vertex_constraints.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "taut/thickness/thickness.hpp"
#include "taut/tighten/tighten.hpp"

namespace taut::tighten {
namespace {

using geom::Vec3;

// An open wiggly rope from (0,0,0) to (10,0,0).
geom::Link wiggly_rope() {
  geom::Component c;
  c.closed = false;
  const int n = 41;
  c.vertices.resize(n, 3);
  for (int i = 0; i < n; ++i) {
    const double x = 10.0 * i / (n - 1);
    c.vertices.row(i) << x, 0.4 * std::sin(x * M_PI / 2.5), 0.4 * std::sin(x * M_PI / 5) * std::sin(x * M_PI / 10);
  }
  geom::Link link;
  link.components.push_back(c);
  return link;
}

TEST(VertexConstraints, ParsesTheThreeKindsAndCounts) {
  geom::Link link = wiggly_rope();
  link.constraint_lines = {"# Constraint fixed 0 0 0 0 0", "# Constraint plane 2 0 0 20 0 40",
                           "# Constraint line 1 1 1 0 0 3 0 10 2"};
  const auto cons = parse_vertex_constraints(link);
  ASSERT_EQ(cons.size(), 4u);
  EXPECT_EQ(cons[0].kind, VertexConstraint::Kind::fixed);
  EXPECT_EQ(cons[1].kind, VertexConstraint::Kind::plane);
  EXPECT_DOUBLE_EQ(cons[1].offset, 10.0);  // normalised: x = 10
  EXPECT_EQ(cons[1].axis, Vec3::UnitX());
  EXPECT_EQ(cons[2].vertex, 10);
  EXPECT_EQ(cons[3].vertex, 11);
  EXPECT_EQ(cons[3].axis, Vec3::UnitZ());
  // The written form parses back to the same constraint.
  geom::Link again = link;
  again.constraint_lines = {constraint_line(cons[1])};
  EXPECT_DOUBLE_EQ(parse_vertex_constraints(again)[0].offset, 10.0);
}

TEST(VertexConstraints, BadLinesSayWhatIsWrong) {
  auto error = [](const std::string& line) {
    geom::Link link = wiggly_rope();
    link.constraint_lines = {line};
    try {
      parse_vertex_constraints(link);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error("# Constraint bolted 0 0 0 0 0").find("fixed, plane or line"), std::string::npos);
  EXPECT_NE(error("# Constraint fixed 0 0 0").find("expected 3 numbers"), std::string::npos);
  EXPECT_NE(error("# Constraint fixed 0 0 0 0 41").find("do not exist"), std::string::npos);
  EXPECT_NE(error("# Constraint fixed 0 0 0 1 0").find("component 1 does not exist"), std::string::npos);
  EXPECT_NE(error("# Constraint plane 0 0 0 1 0 0").find("normal is zero"), std::string::npos);
  EXPECT_NE(error("# Constraint line 0 0 0 0 0 0 0 0").find("direction is zero"), std::string::npos);
}

TEST(VertexConstraints, ProjectionAndImposition) {
  geom::Link link = wiggly_rope();
  link.constraint_lines = {"# Constraint fixed 0 0 0 0 0", "# Constraint plane 0 0 1 0.5 0 20",
                           "# Constraint line 10 0 0 0 1 0 0 40"};
  const auto cons = parse_vertex_constraints(link);
  Eigen::VectorXd v = Eigen::VectorXd::Constant(3 * 41, 1.0);
  project_motion(cons, link, v);
  EXPECT_EQ(v.segment<3>(0), Vec3::Zero());
  EXPECT_EQ(v.segment<3>(60), Vec3(1, 1, 0));
  EXPECT_EQ(v.segment<3>(120), Vec3(0, 1, 0));
  EXPECT_EQ(v.segment<3>(3), Vec3(1, 1, 1));  // unconstrained
  const double moved = impose(cons, link);
  EXPECT_GT(moved, 0.0);
  EXPECT_DOUBLE_EQ(link.components[0].vertices(20, 2), 0.5);
  EXPECT_EQ(impose(cons, link), 0.0);
}

// Tightening a rope whose ends are held: they stay exactly where the (scaled) constraints put
// them, and the rope straightens.
TEST(VertexConstraints, TighteningKeepsFixedPlaneAndLineEnds) {
  for (const std::string last : {"# Constraint fixed 10 0 0 0 40", "# Constraint plane 1 0 0 10 0 40",
                                 "# Constraint line 10 0 0 0 0 1 0 40"}) {
    geom::Link link = wiggly_rope();
    link.constraint_lines = {"# Constraint fixed 0 0 0 0 0", last};
    const double rop0 = thickness::measure_thickness(link).ropelength;
    TightenOptions o;
    o.max_steps = 150;
    const auto s = tighten(link, o);
    EXPECT_GT(s.steps, 0) << last;
    EXPECT_LT(s.ropelength, rop0) << last;
    const auto cons = parse_vertex_constraints(link);  // rewritten at the run's scale
    ASSERT_EQ(cons.size(), 2u);
    geom::Link check = link;
    EXPECT_LT(impose(cons, check), 1e-12) << last;
    // The fixed start stays at the origin whatever the scale.
    EXPECT_LT(link.components[0].vertex(0).norm(), 1e-12);
  }
}

TEST(VertexConstraints, ScaleLinkScalesTheLines) {
  geom::Link link = wiggly_rope();
  link.constraint_lines = {"# Constraint fixed 10 0 0 0 40", "# Constraint plane 1 0 0 10 0 40"};
  scale_link(link, 0.5);
  const auto cons = parse_vertex_constraints(link);
  EXPECT_EQ(cons[0].point, Vec3(5, 0, 0));
  EXPECT_DOUBLE_EQ(cons[1].offset, 5.0);
  EXPECT_DOUBLE_EQ(link.components[0].vertices(40, 0), 5.0);
}

}  // namespace
}  // namespace taut::tighten

namespace taut::tighten {
namespace {

// The strut-free boost lengthens the step where nothing is loaded; the residual (and so the stop
// rule) is that of the unboosted direction.
TEST(FreeBoost, SameResidualAndStillConverges) {
  geom::Link a = wiggly_rope(), b = wiggly_rope();
  a.constraint_lines = b.constraint_lines = {"# Constraint fixed 0 0 0 0 0", "# Constraint fixed 10 0 0 0 40"};
  TightenOptions plain, boosted;
  plain.max_steps = boosted.max_steps = 0;
  boosted.free_boost = 10;
  EXPECT_DOUBLE_EQ(tighten(a, plain).residual, tighten(b, boosted).residual);
  boosted.max_steps = 5000;
  const auto s = tighten(b, boosted);
  EXPECT_EQ(s.termination, Termination::converged);
  EXPECT_LE(s.residual, boosted.stop_residual);
  TightenOptions bad;
  bad.free_boost = 0.5;
  EXPECT_THROW(bad.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace taut::tighten
