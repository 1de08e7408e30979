#pragma once
// Central finite differences for gradient tests. Each check counts what it compared so a test
// can assert that it compared something.

#include <Eigen/Core>
#include <cmath>
#include <functional>
#include <limits>

namespace taut::test {

struct FdResult {
  int compared = 0;
  double max_error = 0;  // max |analytic - numeric| / max(1, |numeric|); infinite for NaN or inf
};

inline FdResult check_gradient(const std::function<double(const Eigen::VectorXd&)>& f,
                               const Eigen::VectorXd& x, const Eigen::VectorXd& gradient,
                               double h = 1e-6) {
  FdResult r;
  for (int i = 0; i < x.size(); ++i) {
    Eigen::VectorXd xp = x, xm = x;
    xp[i] += h;
    xm[i] -= h;
    const double numeric = (f(xp) - f(xm)) / (2 * h);
    double err = std::abs(gradient[i] - numeric) / std::max(1.0, std::abs(numeric));
    // A NaN or infinite value is the worst error, never none (std::max(e, NaN) keeps e).
    if (!std::isfinite(err)) err = std::numeric_limits<double>::infinity();
    r.max_error = std::max(r.max_error, err);
    ++r.compared;
  }
  return r;
}

}  // namespace taut::test
