#pragma once
// The rigidity matrix (Ashton et al. Def. 3.1) and the constrained gradient (Def. 2.15, eq. 3-1)
// with the residual |(-grad f)_I| / |grad f| that certifies criticality (Thm. 2.18).

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <array>
#include <vector>

#include "taut/geom/link.hpp"
#include "taut/thickness/critical_pairs.hpp"
#include "taut/thickness/thickness.hpp"
#include "taut/tighten/nnls.hpp"

namespace taut::tighten {

/// Vertex positions of a link as one vector (x0 y0 z0 x1 ...), components in order.
Eigen::VectorXd flatten(const geom::Link& link);
/// Writes positions back into a link of the same shape.
void unflatten(const Eigen::VectorXd& x, geom::Link& link);
/// Index of the first vertex of each component in the flattened layout (plus the total).
std::vector<int> vertex_offsets(const geom::Link& link);

/// Flattened-layout vertex indices a constraint depends on, in the order of its gradient rows:
/// the ends of a strut's two edges; a kink's vertex with the one before and the one after.
std::array<int, 4> strut_vertices(const geom::Link& link, const std::vector<int>& offsets,
                                  const thickness::CriticalPair& strut);
std::array<int, 3> kink_vertices(const geom::Link& link, const std::vector<int>& offsets,
                                 const thickness::Kink& kink);

/// Gradient of the total length (Prop. 3.2), flattened.
Eigen::VectorXd length_gradient(const geom::Link& link);

/// The 3V x (struts + kinks) rigidity matrix: columns -grad d(p,q)/2 for the struts (Prop. 3.3,
/// 12 non-zeros) and -grad MinRad^{+-} for the kinks (Prop. 3.4, 9 non-zeros).
Eigen::SparseMatrix<double> rigidity_matrix(const geom::Link& link,
                                            const std::vector<thickness::CriticalPair>& struts,
                                            const std::vector<thickness::Kink>& kinks);

struct ConstrainedGradient {
  /// (-grad f)_I = -grad f - A Lambda: the steepest descent direction the tube allows.
  Eigen::VectorXd direction;
  /// Lambda >= 0: strut compressions then kink multipliers (Lagrange multipliers, eq. 2-8).
  Eigen::VectorXd multipliers;
  /// |(-grad f)_I| / |grad f|; 0 at a thickness-critical configuration.
  double residual = 0;
  NnlsResult nnls;
};

/// Resolves -grad f against the cone spanned by the columns of A.
/// `initial_free` warm-starts the NNLS (see solve_nnls).
ConstrainedGradient constrained_gradient(const Eigen::SparseMatrix<double>& A,
                                         const Eigen::VectorXd& grad_f,
                                         const NnlsOptions& options = {},
                                         const std::vector<char>& initial_free = {});

}  // namespace taut::tighten
