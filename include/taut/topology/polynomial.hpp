#pragma once
// Exact Laurent polynomials with integer coefficients, in one variable (Alexander, Jones) and in
// two (HOMFLY-PT). Exponents are integers; callers that need half-integer powers (the Jones
// polynomial of a link with an even number of components) store doubled exponents.

#include <cstdint>
#include <map>
#include <string>
#include <utility>

namespace taut::topology {

/// sum_k coefficient[k] * x^k; no zero coefficients are stored.
class Laurent {
 public:
  Laurent() = default;
  static Laurent monomial(std::int64_t coefficient, int exponent);

  const std::map<int, std::int64_t>& terms() const { return terms_; }
  bool is_zero() const { return terms_.empty(); }
  int min_exponent() const;  ///< requires !is_zero()
  int max_exponent() const;  ///< requires !is_zero()
  std::int64_t coefficient(int exponent) const;

  void add(int exponent, std::int64_t coefficient);
  Laurent& operator+=(const Laurent& o);
  Laurent& operator-=(const Laurent& o);
  friend Laurent operator+(Laurent a, const Laurent& b) { return a += b; }
  friend Laurent operator-(Laurent a, const Laurent& b) { return a -= b; }
  friend Laurent operator*(const Laurent& a, const Laurent& b);
  bool operator==(const Laurent&) const = default;

  /// x -> x^-1.
  Laurent inverted() const;
  /// Multiplies by x^k.
  Laurent shifted(int k) const;
  /// Value at x = value (exact, integer).
  std::int64_t evaluate(std::int64_t value) const;

  /// "t^-1 - 1 + t" in increasing powers; `exponent_divisor` 2 prints doubled exponents as
  /// halves ("-q^(1/2) - q^(5/2)"). "0" for the zero polynomial.
  std::string to_string(const std::string& variable, int exponent_divisor = 1) const;

 private:
  std::map<int, std::int64_t> terms_;
};

/// sum coefficient[(a, b)] * v^a * z^b (HOMFLY-PT in the variables v, z).
class Laurent2 {
 public:
  using Exponents = std::pair<int, int>;
  Laurent2() = default;
  static Laurent2 monomial(std::int64_t coefficient, int a, int b);

  const std::map<Exponents, std::int64_t>& terms() const { return terms_; }
  bool is_zero() const { return terms_.empty(); }
  void add(int a, int b, std::int64_t coefficient);
  Laurent2& operator+=(const Laurent2& o);
  friend Laurent2 operator*(const Laurent2& a, const Laurent2& b);
  bool operator==(const Laurent2&) const = default;

  /// Ordered by the power of z, then of v: "2*v^2 - v^4 + v^2*z^2".
  std::string to_string(const std::string& v = "v", const std::string& z = "z") const;

 private:
  std::map<Exponents, std::int64_t> terms_;
};

/// Parses the output of Laurent::to_string / Laurent2::to_string back (used by the invariant
/// table). Throws std::invalid_argument on malformed text.
Laurent parse_laurent(const std::string& text, const std::string& variable,
                      int exponent_divisor = 1);
Laurent2 parse_laurent2(const std::string& text, const std::string& v = "v",
                        const std::string& z = "z");

}  // namespace taut::topology
