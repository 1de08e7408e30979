#include "taut/fem/assembly.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "support/sparse_identical.hpp"

namespace taut::fem {
namespace {

P2Curve helix(int elements) {
  return interpolate([](double t) { return Vec3(std::cos(5 * t), std::sin(5 * t), 0.7 * t); }, elements, false);
}

TEST(Assembly, MassIntegratesConstantsToTheLength) {
  const P2Curve c = helix(40);
  const Eigen::VectorXd one = Eigen::VectorXd::Ones(c.node_count());
  const double length = element_lengths(c).sum();
  EXPECT_NEAR(one.dot(scalar_mass(c) * one), length, 1e-12);
  EXPECT_NEAR(node_weights(c).sum(), length, 1e-12);
  EXPECT_NEAR(length, std::sqrt(25 + 0.49), 1e-5);
}

TEST(Assembly, StiffnessOfAFunctionOfArcLength) {
  // u = arc length along a helix (constant speed): ∫ (∂s u)² ds = length, ∂s of constants is 0.
  const P2Curve c = helix(40);
  const double speed = std::sqrt(25 + 0.49);
  Eigen::VectorXd u(c.node_count());
  for (int i = 0; i < c.node_count(); ++i) u[i] = speed * i / (2.0 * c.element_count());
  const SparseMatrix k = scalar_stiffness(c);
  EXPECT_NEAR(u.dot(k * u), speed, 1e-5);
  EXPECT_NEAR((k * Eigen::VectorXd::Ones(c.node_count())).norm(), 0, 1e-12);
}

TEST(Assembly, TangentialStiffnessAndTangentLoad) {
  // V = X (the identity): τ·∂s X = 1, so the form gives the length; ∫ τ·∂s X ds = length too.
  const P2Curve c = helix(16);
  const double length = element_lengths(c).sum();
  EXPECT_NEAR(c.x.dot(tangential_stiffness(c) * c.x), length, 1e-10);
  EXPECT_NEAR(tangent_load(c).dot(c.x), length, 1e-10);
  EXPECT_NEAR(c.x.dot(vector_form(scalar_stiffness(c)) * c.x), length, 1e-10);
}

TEST(Assembly, TheTripletAssemblerGivesSetFromTripletsMatrixBitForBit) {
  // Repeated entries in an unsorted sequence with values whose sums depend on the order: the
  // cached second call must give setFromTriplets' matrix, and a new sequence a new one.
  std::vector<Eigen::Triplet<double>> t;
  auto fill = [&](double scale) {
    t.clear();
    for (int k = 0; k < 200; ++k) {
      const int r = (7 * k) % 13, c = (5 * k + 3) % 11;
      t.emplace_back(r, c, scale * std::pow(10.0, (k % 9) - 4) * (k % 2 ? 1 : -1) / 3);
    }
    t.emplace_back(12, 10, 0.0);  // an explicit zero stays in the pattern
  };
  TripletAssembler assembler;
  int compared = 0;
  for (double scale : {1.0, 0.7, -2.3}) {
    fill(scale);
    SparseMatrix reference(13, 11);
    reference.setFromTriplets(t.begin(), t.end());
    test::expect_identical(assembler.assemble(13, 11, t), reference);
    EXPECT_EQ(assembler.rebuilt(), compared == 0);
    ++compared;
  }
  t.emplace_back(0, 0, 1.0);  // another sequence
  SparseMatrix reference(13, 11);
  reference.setFromTriplets(t.begin(), t.end());
  test::expect_identical(assembler.assemble(13, 11, t), reference);
  EXPECT_TRUE(assembler.rebuilt());
  test::expect_identical(assembler.assemble(13, 11, t), reference);
  EXPECT_FALSE(assembler.rebuilt());
  EXPECT_EQ(compared, 3);
}

}  // namespace
}  // namespace taut::fem
