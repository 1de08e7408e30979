#include "taut/topology/homfly.hpp"

#include <fmt/format.h>

#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <mutex>
#include <stdexcept>
#include <cerrno>
#include <string>

extern "C" {
#include <gc.h>
#include <homfly.h>
}

namespace taut::topology {
namespace {

std::mutex& library_mutex() {
  static std::mutex m;
  return m;
}

// Jenkins' input: strings, then per string its passes (crossing, +1 over / -1 under), then the
// handedness of each crossing.
std::string jenkins_input(const Diagram& d) {
  std::string s = fmt::format("{}", d.component_count());
  for (const auto& seq : d.components) {
    s += fmt::format(" {}", seq.size());
    for (const Pass& p : seq) s += fmt::format(" {} {}", p.crossing, p.over ? 1 : -1);
  }
  for (int x = 0; x < d.crossing_count(); ++x) s += fmt::format(" {} {}", x, d.signs[x]);
  return s + " ";
}

// Jenkins' polynomial in (L, M) with L P+ + L^-1 P- + M P0 = 0 is ours at L = i/v, M = -i z:
// coef M^m L^l -> coef i^(l-m) z^m v^-l (l - m is always even).
Laurent2 from_jenkins(const Poly& poly) {
  Laurent2 p;
  for (sb4 k = 0; k < poly.len; ++k) {
    const Term& t = poly.term[k];
    const int l = t.l, m = t.m;
    if ((l - m) % 2 != 0) throw std::logic_error("homfly: odd L - M exponent from libhomfly");
    const int sign = ((l - m) / 2) % 2 == 0 ? 1 : -1;
    p.add(-l, m, sign * static_cast<std::int64_t>(t.coef));
  }
  return p;
}

// (v^-1 - v) / z: the factor of each split circle.
Laurent2 split_circle() {
  Laurent2 p;
  p.add(-1, -1, 1);
  p.add(1, -1, -1);
  return p;
}

// The diagram's connected pieces: components joined by a crossing belong to one piece; each piece
// with its crossings renumbered from 0. libhomfly crashes (SIGSEGV) on a split diagram of two or
// more pieces with crossings, and the polynomial of a split union is the product of the pieces'
// times (v^-1 - v) / z for each split.
std::vector<Diagram> split_pieces(const Diagram& d) {
  const int n = d.component_count();
  std::vector<int> root(n);
  for (int c = 0; c < n; ++c) root[c] = c;
  auto find = [&](int c) {
    while (root[c] != c) c = root[c] = root[root[c]];
    return c;
  };
  for (const auto& [over, under] : crossing_components(d)) root[find(over)] = find(under);
  std::vector<Diagram> pieces;
  std::vector<int> piece_of_root(n, -1);
  std::vector<int> renumbered(d.crossing_count(), -1);
  for (int c = 0; c < n; ++c) {
    int& k = piece_of_root[find(c)];
    if (k < 0) {
      k = static_cast<int>(pieces.size());
      pieces.emplace_back();
    }
    Diagram& piece = pieces[static_cast<size_t>(k)];
    std::vector<Pass> seq = d.components[c];
    for (Pass& pass : seq) {
      int& x = renumbered[pass.crossing];
      if (x < 0) {
        x = piece.crossing_count();
        piece.signs.push_back(d.signs[pass.crossing]);
      }
      pass.crossing = x;
    }
    piece.components.push_back(std::move(seq));
  }
  return pieces;
}

// libhomfly on one connected diagram with crossings.
Laurent2 connected_homfly(const Diagram& piece) {
  std::string input = jenkins_input(piece);
  std::lock_guard<std::mutex> lock(library_mutex());
  static const bool gc_ready = [] {
    GC_INIT();
    GC_set_warn_proc([](char*, GC_word) {});  // the library never prints
    return true;
  }();
  (void)gc_ready;
  const Poly* poly = homfly(input.data());
  if (!poly) throw std::runtime_error("homfly: libhomfly returned no polynomial");
  return from_jenkins(*poly);
}

}  // namespace

Laurent2 homfly_polynomial(const Diagram& d) {
  validate_diagram(d);
  if (d.component_count() == 0) throw std::invalid_argument("homfly: empty diagram");
  // libhomfly mishandles strings without crossings: take them out, they only multiply P.
  Diagram core;
  core.signs = d.signs;
  int circles = 0;
  for (const auto& seq : d.components) {
    if (seq.empty()) {
      ++circles;
    } else {
      core.components.push_back(seq);
    }
  }
  Laurent2 p = Laurent2::monomial(1, 0, 0);
  int splits = circles - 1;  // the unknot itself, when there is nothing else
  if (!core.components.empty()) {
    const auto pieces = split_pieces(core);
    for (const Diagram& piece : pieces) p = p * connected_homfly(piece);
    splits = static_cast<int>(pieces.size()) - 1 + circles;
  }
  for (int k = 0; k < splits; ++k) p = p * split_circle();
  return p;
}

void HomflyLimits::validate() const {
  if (in_process_crossings < 0) throw std::invalid_argument("HomflyLimits.in_process_crossings must be >= 0");
  if (max_crossings < 0) throw std::invalid_argument("HomflyLimits.max_crossings must be >= 0");
  if (!(cpu_seconds > 0)) throw std::invalid_argument("HomflyLimits.cpu_seconds must be > 0");
  if (memory_bytes < (std::size_t{64} << 20))
    throw std::invalid_argument("HomflyLimits.memory_bytes must be at least 64 MiB");
}

std::string HomflyLimits::to_string() const {
  return fmt::format("in_process_crossings={} max_crossings={} cpu_seconds={} memory_bytes={}", in_process_crossings,
                     max_crossings, cpu_seconds, memory_bytes);
}

namespace {

// Address space in use now (the child inherits it), from /proc/self/statm.
std::size_t address_space_in_use() {
  std::ifstream statm("/proc/self/statm");
  std::size_t pages = 0;
  statm >> pages;
  return pages * static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
}

[[noreturn]] void child_compute(const Diagram& d, const HomflyLimits& limits, int fd) {
  const rlim_t cpu = static_cast<rlim_t>(std::ceil(limits.cpu_seconds));
  const rlimit cpu_limit{cpu, cpu + 1};
  setrlimit(RLIMIT_CPU, &cpu_limit);
  const rlim_t bytes = static_cast<rlim_t>(address_space_in_use() + limits.memory_bytes);
  const rlimit memory_limit{bytes, bytes};
  setrlimit(RLIMIT_AS, &memory_limit);
  int status = 1;
  try {
    const std::string text = homfly_polynomial(d).to_string();
    std::size_t done = 0;
    while (done < text.size()) {
      const ssize_t w = write(fd, text.data() + done, text.size() - done);
      if (w <= 0) break;
      done += static_cast<std::size_t>(w);
    }
    status = done == text.size() ? 0 : 1;
  } catch (...) {
    status = 1;
  }
  _exit(status);
}

}  // namespace

std::optional<Laurent2> homfly_polynomial_limited(const Diagram& d, const HomflyLimits& limits,
                                                  std::string* error) {
  limits.validate();
  validate_diagram(d);
  auto fail = [&](const std::string& why) -> std::optional<Laurent2> {
    if (error) *error = why;
    return std::nullopt;
  };
  if (d.crossing_count() > limits.max_crossings)
    return fail(fmt::format("not attempted on a {}-crossing diagram (more than {})", d.crossing_count(),
                            limits.max_crossings));
  if (d.crossing_count() <= limits.in_process_crossings) return homfly_polynomial(d);
  int fds[2];
  if (pipe(fds) != 0) return fail("cannot create a pipe for the HOMFLY-PT child process");
  const pid_t pid = fork();
  if (pid < 0) {
    close(fds[0]);
    close(fds[1]);
    return fail("cannot fork the HOMFLY-PT child process");
  }
  if (pid == 0) {
    close(fds[0]);
    child_compute(d, limits, fds[1]);
  }
  close(fds[1]);
  std::string text;
  char buffer[4096];
  for (ssize_t r; (r = read(fds[0], buffer, sizeof buffer)) != 0;) {
    if (r < 0) {
      if (errno == EINTR) continue;
      break;
    }
    text.append(buffer, static_cast<std::size_t>(r));
  }
  close(fds[0]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || text.empty())
    return fail(fmt::format(
        "libhomfly exceeded its limits ({} CPU s, {} MiB) on a {}-crossing diagram", limits.cpu_seconds,
        limits.memory_bytes >> 20, d.crossing_count()));
  return parse_laurent2(text);
}

Laurent2 homfly_mirror(const Laurent2& p) {
  Laurent2 m;
  for (const auto& [key, c] : p.terms()) {
    const int z = key.first, v = key.second;
    m.add(-v, z, v % 2 == 0 ? c : -c);
  }
  return m;
}

Laurent jones_from_homfly(const Laurent2& p) {
  // z = t^(1/2) - t^(-1/2) in doubled exponents: s - s^-1 with s = t^(1/2) -> exponents +-1.
  // Negative powers of z: P * z^k is a polynomial in z for k = components - 1, and the division
  // by (s - 1/s)^k is exact; do it by multiplying everything up to the largest negative power.
  int min_z = 0;
  for (const auto& [key, c] : p.terms()) min_z = std::min(min_z, key.first);
  const int k = -min_z;
  Laurent z_half = Laurent::monomial(1, 1) - Laurent::monomial(1, -1);  // s - 1/s
  std::vector<Laurent> z_powers{Laurent::monomial(1, 0)};
  Laurent total;
  for (const auto& [key, c] : p.terms()) {
    const int zp = key.first + k;  // >= 0
    while (static_cast<int>(z_powers.size()) <= zp) z_powers.push_back(z_powers.back() * z_half);
    total += Laurent::monomial(c, 2 * key.second) * z_powers[zp];  // v = t -> doubled 2*v
  }
  // Divide by (s - 1/s)^k exactly: repeated synthetic division by (s^2 - 1) / s.
  for (int step = 0; step < k; ++step) {
    // total = q * (s - 1/s)  <=>  total * s = q * (s^2 - 1)
    Laurent num = total.shifted(1);
    Laurent q;
    const int lowest = num.is_zero() ? 0 : num.min_exponent();
    while (!num.is_zero()) {
      const int top = num.max_exponent();
      if (top < lowest + 2) throw std::logic_error("jones_from_homfly: inexact division by z");
      const std::int64_t c = num.coefficient(top);
      q.add(top - 2, c);
      num -= Laurent::monomial(c, top) - Laurent::monomial(c, top - 2);
    }
    total = q;
  }
  return total;
}

Laurent conway_from_homfly(const Laurent2& p) {
  Laurent c;
  for (const auto& [key, coef] : p.terms()) c.add(key.first, coef);
  return c;
}

}  // namespace taut::topology
