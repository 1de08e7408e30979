#include "taut/tighten/rigidity.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "support/finite_difference.hpp"
#include "support/shared_data.hpp"
#include "taut/catalog/builtin.hpp"
#include "taut/io/curve_file.hpp"
#include "taut/thickness/minrad.hpp"

namespace taut::tighten {
namespace {

TEST(Rigidity, FlattenRoundTripsAndLengthGradientMatchesFiniteDifferences) {
  geom::Link link = catalog::parametric_trefoil(40);
  link.components.push_back(geom::regular_polygon(9));
  link.components[1].closed = false;
  const Eigen::VectorXd x = flatten(link);
  geom::Link copy = link;
  unflatten(x, copy);
  EXPECT_EQ(copy.components[1].vertices, link.components[1].vertices);
  auto f = [&](const Eigen::VectorXd& y) {
    geom::Link l = link;
    unflatten(y, l);
    return l.length();
  };
  const auto fd = test::check_gradient(f, x, length_gradient(link));
  EXPECT_EQ(fd.compared, 3 * 49);
  EXPECT_LT(fd.max_error, 1e-7);
}

// Every column is minus the gradient of its constraint: checked against finite differences of
// the constraint functions themselves (d(p,q)/2 at fixed s, t, and MinRad+-).
TEST(Rigidity, ColumnsAreMinusConstraintGradients) {
  const geom::Link link = catalog::parametric_trefoil(60);
  const auto report = thickness::measure_thickness(link);
  auto struts =
      thickness::critical_pairs_within(link, geom::EdgeTree(link), thickness::ArcData(link),
                                       2 * report.thickness * 1.5, report.vb_gap);
  std::vector<thickness::Kink> kinks = {{0, 5, +1, 0}, {0, 17, -1, 0}};
  ASSERT_GT(struts.size(), 0u);
  const auto A = rigidity_matrix(link, struts, kinks);
  ASSERT_EQ(A.cols(), static_cast<long>(struts.size() + kinks.size()));
  const Eigen::VectorXd x = flatten(link);
  int compared = 0;
  for (size_t k = 0; k < struts.size(); ++k) {
    const auto& s = struts[k];
    auto f = [&](const Eigen::VectorXd& y) {
      geom::Link l = link;
      unflatten(y, l);
      const auto& c = l.components[0];
      const geom::Vec3 p = (1 - s.s) * c.vertex(s.edge_a) + s.s * c.vertex(c.edge_end(s.edge_a));
      const geom::Vec3 q = (1 - s.t) * c.vertex(s.edge_b) + s.t * c.vertex(c.edge_end(s.edge_b));
      return (p - q).norm() / 2;
    };
    const Eigen::VectorXd column = -Eigen::VectorXd(A.col(static_cast<long>(k)));
    const auto fd = test::check_gradient(f, x, column);
    EXPECT_LT(fd.max_error, 1e-7);
    compared += fd.compared;
  }
  for (size_t k = 0; k < kinks.size(); ++k) {
    const auto& kk = kinks[k];
    auto f = [&](const Eigen::VectorXd& y) {
      geom::Link l = link;
      unflatten(y, l);
      const auto m = thickness::vertex_minrads(l)[0][kk.vertex];
      return kk.side > 0 ? m.plus : m.minus;
    };
    const Eigen::VectorXd column = -Eigen::VectorXd(A.col(static_cast<long>(struts.size() + k)));
    const auto fd = test::check_gradient(f, x, column, 1e-7);
    EXPECT_LT(fd.max_error, 1e-5);
    compared += fd.compared;
  }
  EXPECT_GT(compared, 0);
}

TEST(Rigidity, FreeCurveHasResidualOne) {
  geom::Link link = catalog::parametric_trefoil(50);
  const Eigen::SparseMatrix<double> A(3 * 50, 0);
  const auto cg = constrained_gradient(A, length_gradient(link));
  EXPECT_NEAR(cg.residual, 1.0, 1e-15);
}

TEST(Rigidity, TightAtlasHopfLinkIsNearlyCritical) {
  TAUT_REQUIRE_SHARED(path, "tight_cc0/2_2_1.tsv");
  const geom::Link link = io::read_curve_file(path);
  thickness::ThicknessOptions options;
  options.tolerance = 1e-3;
  const auto r = thickness::measure_thickness(link, options);
  const auto A = rigidity_matrix(link, r.struts, r.kinks);
  const auto cg = constrained_gradient(A, length_gradient(link));
  // Balanced by its struts and kinks (Thm. 2.18): far below the residual 1 of a free curve.
  EXPECT_LT(cg.residual, 1e-3);
  EXPECT_TRUE((cg.multipliers.array() >= 0).all());
}

}  // namespace
}  // namespace taut::tighten
