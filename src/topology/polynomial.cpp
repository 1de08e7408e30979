#include "taut/topology/polynomial.hpp"

#include <fmt/format.h>

#include <cctype>
#include <stdexcept>
#include <vector>

namespace taut::topology {
namespace {

template <class Map, class Key>
void add_term(Map& terms, const Key& key, std::int64_t c) {
  if (c == 0) return;
  auto [it, inserted] = terms.try_emplace(key, c);
  if (!inserted) {
    it->second += c;
    if (it->second == 0) terms.erase(it);
  }
}

std::string power(const std::string& var, int exponent, int divisor) {
  if (exponent == 0) return "";
  if (exponent == divisor) return var;
  if (exponent % divisor == 0) return fmt::format("{}^{}", var, exponent / divisor);
  return fmt::format("{}^({}/{})", var, exponent, divisor);
}

// Appends " + c*m" / " - c*m" / "c*m" for a monomial text m ("" for a constant).
void append_term(std::string& out, std::int64_t c, const std::string& monomial) {
  const bool negative = c < 0;
  const std::int64_t magnitude = negative ? -c : c;
  if (out.empty()) {
    if (negative) out += "-";
  } else {
    out += negative ? " - " : " + ";
  }
  if (monomial.empty()) {
    out += std::to_string(magnitude);
  } else {
    if (magnitude != 1) out += std::to_string(magnitude) + "*";
    out += monomial;
  }
}

// A small recursive-descent reader of the sums printed above.
class TermReader {
 public:
  explicit TermReader(const std::string& text) : s_(text) {}

  bool at_end() {
    skip_space();
    return i_ >= s_.size();
  }
  void skip_space() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  bool consume(char c) {
    skip_space();
    if (i_ < s_.size() && s_[i_] == c) {
      ++i_;
      return true;
    }
    return false;
  }
  bool consume_word(const std::string& w) {
    skip_space();
    if (s_.compare(i_, w.size(), w) == 0) {
      i_ += w.size();
      return true;
    }
    return false;
  }
  bool peek_digit() {
    skip_space();
    return i_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[i_]));
  }
  std::int64_t integer() {
    skip_space();
    const std::size_t start = i_;
    if (i_ < s_.size() && (s_[i_] == '-' || s_[i_] == '+')) ++i_;
    while (i_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[i_]))) ++i_;
    if (start == i_ || (i_ == start + 1 && !std::isdigit(static_cast<unsigned char>(s_[start]))))
      fail("an integer");
    return std::stoll(s_.substr(start, i_ - start));
  }
  // "^k", "^(k)", "^(k/d)" in units of 1/divisor; 1 (= one unit of divisor) when absent.
  int exponent(int divisor) {
    if (!consume('^')) return divisor;
    if (consume('(')) {
      const std::int64_t num = integer();
      std::int64_t den = 1;
      if (consume('/')) den = integer();
      if (!consume(')')) fail("')'");
      if (den <= 0 || (num * divisor) % den != 0) fail("an exponent in units of 1/" + std::to_string(divisor));
      return static_cast<int>(num * divisor / den);
    }
    return static_cast<int>(integer() * divisor);
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw std::invalid_argument(
        fmt::format("polynomial '{}': expected {} at character {}", s_, what, i_ + 1));
  }

 private:
  const std::string& s_;
  std::size_t i_ = 0;
};

// Reads "[+|-] [c] [*] var^e [*] var2^f ..." and calls on_term(c, exponents per variable).
template <class OnTerm>
void read_sum(const std::string& text, const std::vector<std::string>& vars, int divisor,
              OnTerm&& on_term) {
  TermReader r(text);
  if (r.at_end()) r.fail("a term");
  bool first = true;
  while (!r.at_end()) {
    std::int64_t sign = 1;
    if (r.consume('-')) {
      sign = -1;
    } else if (!r.consume('+') && !first) {
      r.fail("'+' or '-'");
    }
    first = false;
    std::int64_t c = 1;
    bool has_coefficient = false;
    if (r.peek_digit()) {
      c = r.integer();
      has_coefficient = true;
      r.consume('*');
    }
    std::vector<int> e(vars.size(), 0);
    bool any_variable = false;
    for (bool more = true; more;) {
      more = false;
      for (std::size_t k = 0; k < vars.size(); ++k) {
        if (r.consume_word(vars[k])) {
          e[k] += r.exponent(divisor);
          any_variable = true;
          more = r.consume('*');
          break;
        }
      }
    }
    if (!has_coefficient && !any_variable) r.fail("a coefficient or a variable");
    on_term(sign * c, e);
  }
}

}  // namespace

Laurent Laurent::monomial(std::int64_t coefficient, int exponent) {
  Laurent p;
  p.add(exponent, coefficient);
  return p;
}

int Laurent::min_exponent() const { return terms_.begin()->first; }
int Laurent::max_exponent() const { return terms_.rbegin()->first; }

std::int64_t Laurent::coefficient(int exponent) const {
  const auto it = terms_.find(exponent);
  return it == terms_.end() ? 0 : it->second;
}

void Laurent::add(int exponent, std::int64_t c) { add_term(terms_, exponent, c); }

Laurent& Laurent::operator+=(const Laurent& o) {
  for (const auto& [e, c] : o.terms_) add(e, c);
  return *this;
}

Laurent& Laurent::operator-=(const Laurent& o) {
  for (const auto& [e, c] : o.terms_) add(e, -c);
  return *this;
}

Laurent operator*(const Laurent& a, const Laurent& b) {
  Laurent p;
  for (const auto& [ea, ca] : a.terms_)
    for (const auto& [eb, cb] : b.terms_) p.add(ea + eb, ca * cb);
  return p;
}

Laurent Laurent::inverted() const {
  Laurent p;
  for (const auto& [e, c] : terms_) p.add(-e, c);
  return p;
}

Laurent Laurent::shifted(int k) const {
  Laurent p;
  for (const auto& [e, c] : terms_) p.add(e + k, c);
  return p;
}

std::int64_t Laurent::evaluate(std::int64_t value) const {
  if (terms_.empty()) return 0;
  if (min_exponent() < 0 && value != 1 && value != -1)
    throw std::invalid_argument("Laurent::evaluate: negative powers at a value other than +-1");
  std::int64_t sum = 0;
  for (const auto& [e, c] : terms_) {
    std::int64_t p = 1;
    const int n = e < 0 ? -e : e;
    for (int k = 0; k < n; ++k) p *= value;
    sum += c * p;
  }
  return sum;
}

std::string Laurent::to_string(const std::string& variable, int divisor) const {
  if (terms_.empty()) return "0";
  std::string out;
  for (const auto& [e, c] : terms_) append_term(out, c, power(variable, e, divisor));
  return out;
}

Laurent2 Laurent2::monomial(std::int64_t coefficient, int a, int b) {
  Laurent2 p;
  p.add(a, b, coefficient);
  return p;
}

void Laurent2::add(int a, int b, std::int64_t c) { add_term(terms_, Exponents{b, a}, c); }

Laurent2& Laurent2::operator+=(const Laurent2& o) {
  for (const auto& [key, c] : o.terms_) add_term(terms_, key, c);
  return *this;
}

Laurent2 operator*(const Laurent2& a, const Laurent2& b) {
  Laurent2 p;
  for (const auto& [ka, ca] : a.terms_)
    for (const auto& [kb, cb] : b.terms_)
      add_term(p.terms_, Laurent2::Exponents{ka.first + kb.first, ka.second + kb.second},
               ca * cb);
  return p;
}

std::string Laurent2::to_string(const std::string& v, const std::string& z) const {
  if (terms_.empty()) return "0";
  std::string out;
  // Keys are stored (z power, v power) so the map order is the print order.
  for (const auto& [key, c] : terms_) {
    const std::string pv = power(v, key.second, 1);
    const std::string pz = power(z, key.first, 1);
    append_term(out, c, pv.empty() ? pz : (pz.empty() ? pv : pv + "*" + pz));
  }
  return out;
}

Laurent parse_laurent(const std::string& text, const std::string& variable, int divisor) {
  Laurent p;
  if (text == "0") return p;
  read_sum(text, {variable}, divisor,
           [&](std::int64_t c, const std::vector<int>& e) { p.add(e[0], c); });
  return p;
}

Laurent2 parse_laurent2(const std::string& text, const std::string& v, const std::string& z) {
  Laurent2 p;
  if (text == "0") return p;
  read_sum(text, {v, z}, 1,
           [&](std::int64_t c, const std::vector<int>& e) { p.add(e[0], e[1], c); });
  return p;
}

}  // namespace taut::topology
