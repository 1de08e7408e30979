#pragma once
// Doubly-critical self-distances of a polygon (Ashton et al. Def. 2.2, Fig. 3, Def. 2.9):
// local minima of the self-distance function, found edge pair by edge pair with the edge tree.

#include <optional>
#include <vector>

#include "taut/geom/chain_tree.hpp"
#include "taut/geom/link.hpp"

namespace taut::thickness {

using geom::Vec3;

enum class PairKind { edge_edge, vertex_edge, vertex_vertex };

/// A chord between p on edge (comp_a, edge_a) at parameter s and q on edge (comp_b, edge_b) at
/// parameter t: p = (1-s) v_a + s v_{a+1}. Vertex ends are stored as s = 0 of the edge that
/// starts there (s = 1 only at the last vertex of an open component).
struct CriticalPair {
  int comp_a = 0, edge_a = 0;
  double s = 0;
  int comp_b = 0, edge_b = 0;
  double t = 0;
  double distance = 0;
  Vec3 p = Vec3::Zero(), q = Vec3::Zero();
  PairKind kind = PairKind::edge_edge;
};

/// Arc data of a link used to prune pairs that cannot be doubly critical: by Fenchel's theorem
/// every arc joining the two ends of a doubly-critical chord turns by at least pi (the argument
/// of Ashton et al. Lemma 2.7), and pairs outside the VB set are skipped by index gap.
class ArcData {
 public:
  explicit ArcData(const geom::Link& link);

  /// Total turning of the vertices strictly inside the forward arc from edge i to edge j (i < j,
  /// same component): vertices i+1 .. j.
  double forward_turning(int comp, int i, int j) const;
  double total_turning(int comp) const { return prefix_[comp].back(); }
  bool closed(int comp) const { return closed_[comp]; }
  int edge_count(int comp) const { return edges_[comp]; }

  /// Whether two runs of edges [a0, a1), [b0, b1) of one component (a0 <= b0) may hold a pair
  /// both of whose arcs turn by at least min_turning. Conservative: may answer true needlessly.
  bool may_turn(int comp, int a0, int a1, int b0, int b1, double min_turning) const;
  /// Whether the runs may hold a pair with index gap at least min_gap (the VB set).
  bool may_have_gap(int comp, int a0, int a1, int b0, int b1, int min_gap) const;
  /// Index gap of edges i < j: the smaller number of vertices between them.
  int gap(int comp, int i, int j) const;
  /// Edges that share a vertex (or are the same edge).
  bool adjacent(int comp, int i, int j) const;

 private:
  std::vector<std::vector<double>> prefix_;  // prefix_[k][m] = sum of turning of vertices < m
  std::vector<bool> closed_;
  std::vector<int> edges_;
};

/// The local minima of the self-distance function on the edge pair (a, b), which must not share
/// a vertex: none, one, or the two end chords of a parallel family.
std::vector<CriticalPair> critical_pairs_on_edges(const geom::Link& link, int comp_a, int edge_a,
                                                  int comp_b, int edge_b);

/// The shortest doubly-critical chord, or nothing when the polygon has none.
std::optional<CriticalPair> shortest_critical_pair(const geom::Link& link,
                                                   const geom::EdgeTree& tree, const ArcData& arcs);

/// All doubly-critical chords of length <= max_distance whose edges are at least min_gap apart
/// (min_gap <= 1 means no VB restriction), without duplicates.
std::vector<CriticalPair> critical_pairs_within(const geom::Link& link, const geom::EdgeTree& tree,
                                                const ArcData& arcs, double max_distance,
                                                int min_gap);

/// The same by testing every edge pair; for tests.
std::vector<CriticalPair> critical_pairs_within_brute_force(const geom::Link& link,
                                                            double max_distance, int min_gap);

/// Shortest distance between any two points whose edges are at least min_gap apart (critical or
/// not): the self-distance term of the constraint thickness CThi (Def. 2.5).
double shortest_vb_distance(const geom::Link& link, const geom::EdgeTree& tree, const ArcData& arcs,
                            int min_gap);

}  // namespace taut::thickness
