#include "taut/topology/alexander.hpp"

#include <array>
#include <stdexcept>
#include <vector>

namespace taut::topology {
namespace {

// Entries of the Alexander matrix: a + b t.
struct Linear {
  std::int64_t a = 0, b = 0;
};

struct Matrix {
  int n = 0;  // square n x n
  std::vector<Linear> entries;
  Linear& at(int r, int c) { return entries[static_cast<std::size_t>(r) * n + c]; }
};

// Arcs end at under-passes: the arc of each pass is the one it lies on (for an under-pass, the
// incoming arc). Returns the number of arcs, or -1 when a component of a link is never under
// (then that component lifts off: the link is split).
int label_arcs(const Diagram& d, std::vector<int>& arc_over, std::vector<int>& arc_in,
               std::vector<int>& arc_out) {
  const int n = d.crossing_count();
  arc_over.assign(n, -1);
  arc_in.assign(n, -1);
  arc_out.assign(n, -1);
  int arcs = 0;
  for (const auto& seq : d.components) {
    int first_under = -1;
    for (int i = 0; i < static_cast<int>(seq.size()); ++i)
      if (!seq[i].over) {
        first_under = i;
        break;
      }
    if (first_under < 0) return -1;
    const int m = static_cast<int>(seq.size());
    const int first_arc = arcs;
    int current = arcs;  // the arc leaving the first under-pass
    for (int k = 1; k <= m; ++k) {
      const Pass& p = seq[(first_under + k) % m];
      if (p.over) {
        arc_over[p.crossing] = current;
      } else {
        arc_in[p.crossing] = current;
        const bool wraps = k == m;
        arc_out[p.crossing] = wraps ? first_arc : current + 1;
        if (!wraps) ++current;
      }
    }
    arcs = current + 1;
  }
  return arcs;
}

Matrix alexander_matrix(const Diagram& d, bool& split) {
  std::vector<int> over, in, out;
  const int arcs = label_arcs(d, over, in, out);
  split = arcs < 0;
  Matrix M;
  if (split) return M;
  M.n = d.crossing_count();
  if (arcs != M.n) throw std::logic_error("alexander: arcs and crossings differ");
  M.entries.assign(static_cast<std::size_t>(M.n) * M.n, {});
  for (int x = 0; x < M.n; ++x) {
    Linear &k = M.at(x, over[x]), &i = M.at(x, in[x]), &j = M.at(x, out[x]);
    if (d.signs[x] > 0) {
      k.a += 1, k.b -= 1;
      i.b += 1;
      j.a -= 1;
    } else {
      k.a -= 1, k.b += 1;
      i.a += 1;
      j.b -= 1;
    }
  }
  return M;
}

// Arithmetic modulo a prime below 2^31, fixed at compile time so the compiler divides fast.
template <std::uint64_t P>
struct Field {
  static std::uint64_t reduce(std::int64_t v) {
    const std::int64_t r = v % static_cast<std::int64_t>(P);
    return static_cast<std::uint64_t>(r < 0 ? r + static_cast<std::int64_t>(P) : r);
  }
  static std::uint64_t mul(std::uint64_t a, std::uint64_t b) { return a * b % P; }
  static std::uint64_t power(std::uint64_t a, std::uint64_t e) {
    std::uint64_t r = 1;
    for (; e; e >>= 1, a = mul(a, a))
      if (e & 1) r = mul(r, a);
    return r;
  }
  static std::uint64_t inverse(std::uint64_t a) { return power(a, P - 2); }

  // Determinant of the minor (last row and column deleted) at t, by elimination.
  static std::uint64_t minor_at(const Matrix& M, std::uint64_t t) {
    const int m = M.n - 1;
    std::vector<std::uint64_t> A(static_cast<std::size_t>(m) * m);
    for (int r = 0; r < m; ++r)
      for (int c = 0; c < m; ++c) {
        const Linear& e = M.entries[static_cast<std::size_t>(r) * M.n + c];
        A[static_cast<std::size_t>(r) * m + c] = (reduce(e.a) + mul(reduce(e.b), t)) % P;
      }
    std::uint64_t det = 1;
    for (int col = 0; col < m; ++col) {
      int pivot = col;
      while (pivot < m && A[static_cast<std::size_t>(pivot) * m + col] == 0) ++pivot;
      if (pivot == m) return 0;
      if (pivot != col) {
        for (int c = 0; c < m; ++c)
          std::swap(A[static_cast<std::size_t>(pivot) * m + c], A[static_cast<std::size_t>(col) * m + c]);
        det = (P - det) % P;
      }
      std::uint64_t* prow = &A[static_cast<std::size_t>(col) * m];
      det = mul(det, prow[col]);
      const std::uint64_t inv = inverse(prow[col]);
      for (int r = col + 1; r < m; ++r) {
        std::uint64_t* row = &A[static_cast<std::size_t>(r) * m];
        if (row[col] == 0) continue;
        const std::uint64_t f = mul(row[col], inv);
        for (int c = col; c < m; ++c)
          if (prow[c]) row[c] = (row[c] + P - mul(f, prow[c])) % P;
      }
    }
    return det;
  }

  // Coefficients (low to high, degree <= m) of the minor modulo P, by Newton interpolation at
  // t = 1 .. m + 1.
  static std::vector<std::uint64_t> minor_coefficients(const Matrix& M) {
    const int m = M.n - 1;
    const int points = m + 1;
    std::vector<std::uint64_t> xs(points), dd(points);
    for (int k = 0; k < points; ++k) {
      xs[k] = static_cast<std::uint64_t>(k + 1);
      dd[k] = minor_at(M, xs[k]);
    }
    for (int level = 1; level < points; ++level)
      for (int k = points - 1; k >= level; --k) {
        const std::uint64_t num = (dd[k] + P - dd[k - 1]) % P;
        dd[k] = mul(num, inverse((xs[k] + P - xs[k - level]) % P));
      }
    // Expand the Newton form into monomial coefficients.
    std::vector<std::uint64_t> coef(points, 0);
    for (int k = points - 1; k >= 0; --k) {
      // coef = coef * (t - xs[k]) + dd[k]
      std::vector<std::uint64_t> next(points, 0);
      for (int e = 0; e < points; ++e) {
        if (!coef[e]) continue;
        if (e + 1 < points) next[e + 1] = (next[e + 1] + coef[e]) % P;
        next[e] = (next[e] + P - mul(coef[e], xs[k])) % P;
      }
      next[0] = (next[0] + dd[k]) % P;
      coef = std::move(next);
    }
    return coef;
  }
};

constexpr std::uint64_t kP1 = 2147483647;  // 2^31 - 1
constexpr std::uint64_t kP2 = 2147483629;
constexpr std::uint64_t kP3 = 2147483587;

// Signed integer with residues r1, r2 (|value| < P1 P2 / 2), by the Chinese remainder theorem.
std::int64_t recover(std::uint64_t r1, std::uint64_t r2) {
  using F2 = Field<kP2>;
  const std::uint64_t inv = F2::inverse(kP1 % kP2);
  const std::uint64_t k = F2::mul((r2 + kP2 - r1 % kP2) % kP2, inv);
  // Both below 2^62: no overflow.
  const auto value = static_cast<std::int64_t>(r1 + k * kP1);
  const auto modulus = static_cast<std::int64_t>(kP1 * kP2);
  return value > modulus / 2 ? value - modulus : value;
}

// The unit +-t^m that makes the polynomial normalised (see the header).
Laurent normalise(Laurent p, bool knot) {
  if (p.is_zero()) return p;
  if (knot) {
    const int lo = p.min_exponent(), hi = p.max_exponent();
    if ((lo + hi) % 2 != 0)
      throw std::logic_error("alexander: a knot's polynomial is not symmetric");
    p = p.shifted(-(lo + hi) / 2);
    std::int64_t at_one = 0;
    for (const auto& [e, c] : p.terms()) at_one += c;
    if (at_one < 0) p = Laurent() - p;
    return p;
  }
  p = p.shifted(-p.min_exponent());
  if (p.coefficient(0) < 0) p = Laurent() - p;
  return p;
}

}  // namespace

Laurent alexander_polynomial(const Diagram& d) {
  validate_diagram(d);
  const bool knot = d.component_count() == 1;
  if (d.component_count() == 0) throw std::invalid_argument("alexander: empty diagram");
  if (d.crossing_count() == 0) return knot ? Laurent::monomial(1, 0) : Laurent();
  bool split = false;
  const Matrix M = alexander_matrix(d, split);
  if (split) return Laurent();
  if (M.n == 1) return normalise(Laurent::monomial(1, 0), knot);
  const auto c1 = Field<kP1>::minor_coefficients(M);
  const auto c2 = Field<kP2>::minor_coefficients(M);
  const auto c3 = Field<kP3>::minor_coefficients(M);
  Laurent p;
  for (std::size_t e = 0; e < c1.size(); ++e) {
    const std::int64_t v = recover(c1[e], c2[e]);
    if (Field<kP3>::reduce(v) != c3[e])
      throw std::overflow_error("alexander: coefficients exceed 61 bits");
    p.add(static_cast<int>(e), v);
  }
  return normalise(p, knot);
}

std::int64_t knot_determinant(const Laurent& alexander) {
  const std::int64_t v = alexander.evaluate(-1);
  return v < 0 ? -v : v;
}

}  // namespace taut::topology
