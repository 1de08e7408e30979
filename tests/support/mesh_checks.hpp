#pragma once
// Checks shared by the mesh tests (tubes, triangulated surfaces).

#include <gtest/gtest.h>

#include <map>
#include <utility>

#include "taut/geom/tube.hpp"

namespace taut::testing {

// Every undirected edge in exactly two triangles (watertight), every directed edge in exactly
// one (consistent orientation); returns the number of edges checked.
inline int check_closed_manifold(const geom::TriangleMesh& m) {
  std::map<std::pair<int, int>, int> directed;
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
  int edges = 0;
  for (const auto& [e, count] : directed) {
    EXPECT_EQ(count, 1) << "directed edge " << e.first << "-" << e.second;
    EXPECT_EQ(directed.count({e.second, e.first}), 1u)
        << "edge " << e.first << "-" << e.second << " is a border";
    ++edges;
  }
  return edges;
}

}  // namespace taut::testing
