#pragma once
// The sparse Cholesky factorization the tightener uses: CHOLMOD, simplicial (the systems are
// small and sparse, and it needs no BLAS threads), with CHOLMOD's own messages off — the library
// never prints; callers check info() and report failures.

#include <Eigen/CholmodSupport>
#include <Eigen/Sparse>

namespace taut::tighten {

class QuietCholesky : public Eigen::CholmodDecomposition<Eigen::SparseMatrix<double>, Eigen::Lower> {
 public:
  QuietCholesky() {
    setMode(Eigen::CholmodSimplicialLLt);
    cholmod().print = 0;
  }
};

}  // namespace taut::tighten
