#pragma once
// Bit-for-bit equality of two sparse matrices (pattern, explicit zeros and values), for the
// assemblers that promise the matrix setFromTriplets would give.

#include <gtest/gtest.h>

#include <Eigen/Sparse>

namespace taut::test {

inline void expect_identical(const Eigen::SparseMatrix<double>& a, const Eigen::SparseMatrix<double>& b) {
  ASSERT_EQ(a.rows(), b.rows());
  ASSERT_EQ(a.cols(), b.cols());
  ASSERT_EQ(a.nonZeros(), b.nonZeros());
  for (int j = 0; j <= a.outerSize(); ++j) ASSERT_EQ(a.outerIndexPtr()[j], b.outerIndexPtr()[j]);
  for (int k = 0; k < a.nonZeros(); ++k) {
    ASSERT_EQ(a.innerIndexPtr()[k], b.innerIndexPtr()[k]);
    ASSERT_EQ(a.valuePtr()[k], b.valuePtr()[k]) << "entry " << k;
  }
}

}  // namespace taut::test
