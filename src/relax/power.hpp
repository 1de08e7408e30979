#pragma once
// (Private to src/relax.) x^e for x >= 0 and a fixed exponent: exact shortcuts by products and
// square roots where 4e is an integer (the exponents the relaxation uses), std::pow otherwise.
// The energy's kernels take a few hundred thousand powers per step: std::pow was most of it.

#include <cmath>

namespace taut::relax::detail {

class Power {
 public:
  explicit Power(double exponent) : exponent_(exponent) {
    const double quarters = 4 * std::abs(exponent);
    fast_ = quarters == std::floor(quarters) && quarters <= 64;
    if (fast_) {
      whole_ = static_cast<int>(quarters) / 4;
      quarter_ = static_cast<int>(quarters) % 4;
    }
  }

  double operator()(double x) const {
    if (!fast_) return std::pow(x, exponent_);
    double r = 1;
    for (int k = 0; k < whole_; ++k) r *= x;
    if (quarter_ == 2) {
      r *= std::sqrt(x);
    } else if (quarter_ != 0) {
      const double root = std::sqrt(x), fourth = std::sqrt(root);
      r *= quarter_ == 1 ? fourth : root * fourth;
    }
    return exponent_ < 0 ? 1 / r : r;
  }

 private:
  double exponent_;
  bool fast_ = false;
  int whole_ = 0, quarter_ = 0;
};

}  // namespace taut::relax::detail
