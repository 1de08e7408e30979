#pragma once
// An oriented link diagram as a signed Gauss code: for each component the cyclic sequence of its
// passes through crossings (over or under), and the sign of each crossing. This is all the
// invariants need; PD codes and projections of space curves are turned into it.
//
// Sign convention: a crossing is positive (right-handed, +1) when the over strand, turned
// counter-clockwise by less than pi, points along the under strand (both seen from the viewer).

#include <array>
#include <string>
#include <utility>
#include <vector>

namespace taut::topology {

struct Pass {
  int crossing = 0;
  bool over = false;
  bool operator==(const Pass&) const = default;
};

struct Diagram {
  /// Cyclic sequence of passes along each component, in its direction. An empty sequence is a
  /// component with no crossings (a split circle).
  std::vector<std::vector<Pass>> components;
  /// +1 or -1 for each crossing.
  std::vector<int> signs;

  int crossing_count() const { return static_cast<int>(signs.size()); }
  int component_count() const { return static_cast<int>(components.size()); }
  bool operator==(const Diagram&) const = default;
};

/// Throws std::invalid_argument unless every crossing is passed exactly once over and once under
/// and every sign is +-1.
void validate_diagram(const Diagram& d);

/// The mirror image: every crossing switched (over <-> under), so every sign flips.
Diagram mirror(const Diagram& d);

/// The diagram with component c traversed backwards: crossings between c and another component
/// change sign, self-crossings of c do not.
Diagram reverse_component(const Diagram& d, int c);

/// Component of each crossing's over and under strand: {over, under}.
std::vector<std::pair<int, int>> crossing_components(const Diagram& d);

/// Linking numbers lk(i, j) for i < j, in the order (0,1), (0,2), ..., (1,2), ...
std::vector<int> linking_numbers(const Diagram& d);

/// Sum of the crossing signs.
int writhe(const Diagram& d);

/// PD code in the KnotTheory convention (edges labelled 1.. along each component in turn;
/// X[i,j,k,l] lists the four edges counter-clockwise from the incoming under-strand):
/// "[[1,5,2,4],[3,1,4,6],[5,3,6,2]]". Components without crossings have no edges in a PD code
/// and are not written.
std::string to_pd_string(const Diagram& d);
/// The crossings of to_pd_string, as numbers.
std::vector<std::array<int, 4>> pd_crossings(const Diagram& d);

}  // namespace taut::topology
