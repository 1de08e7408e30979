#include "taut/topology/pd_code.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "support/shared_data.hpp"
#include "taut/io/parse_error.hpp"

namespace taut::topology {
namespace {

std::string error_of(const std::string& code) {
  try {
    diagram_from_pd(parse_pd_code(code, "input.pd"), "input.pd");
  } catch (const io::ParseError& e) {
    return e.what();
  }
  return "";
}

TEST(PdCode, ThreeSpellingsGiveOneDiagram) {
  const Diagram a = diagram_from_pd(parse_pd_code("pd:[[1,4,2,5],[3,6,4,1],[5,2,6,3]]", "a"), "a");
  const Diagram b = diagram_from_pd(parse_pd_code("PD[X[1, 4, 2, 5], X[3, 6, 4, 1],\n X[5, 2, 6, 3]]", "b"), "b");
  const Diagram c = diagram_from_pd(parse_pd_code("0 3 1 4 -1\n2 5 3 0 -1\n# comment\n4 1 5 2 -1\n", "c"), "c");
  EXPECT_EQ(a, b);
  EXPECT_EQ(a, c);
  ASSERT_EQ(a.crossing_count(), 3);
  EXPECT_EQ(a.signs, (std::vector<int>{-1, -1, -1}));  // the Knot Atlas 3_1 is left-handed
  EXPECT_EQ(a.component_count(), 1);
}

TEST(PdCode, LoopsAndEmptyCodes) {
  const Diagram loop = diagram_from_pd(parse_pd_code("PD[Loop[1]]", "x"), "x");
  EXPECT_EQ(loop.component_count(), 1);
  EXPECT_EQ(loop.crossing_count(), 0);
  EXPECT_EQ(diagram_from_pd(parse_pd_code("pd:[]", "x"), "x").component_count(), 1);
}

TEST(PdCode, LinkComponentsAreFound) {
  // L2a1: the Hopf link; labels run against KnotTheory's order on one component.
  const Diagram d = diagram_from_pd(parse_pd_code("PD[X[4, 1, 3, 2], X[2, 3, 1, 4]]", "x"), "x");
  EXPECT_EQ(d.component_count(), 2);
  EXPECT_EQ(d.signs, (std::vector<int>{-1, -1}));
}

TEST(PdCode, MalformedCodesSayWhatIsWrong) {
  EXPECT_NE(error_of("pd:[[1,5,2,4],[3,1,4,6],[5,3,6,7]]").find("occurs 1 time"), std::string::npos);
  EXPECT_NE(error_of("pd:[[1,5,2,4],[3,1,4],[5,3,6,2]]").find("crossing 2: expected 4 edge labels"), std::string::npos);
  EXPECT_NE(error_of("pd:[[1,5,2,4],[3,1,4,6],[5,3,6,2]").find("expected a PD code"), std::string::npos);
  EXPECT_NE(error_of("PD[X[1, 4, 2, 5], X[3, 6, 4]]").find("input.pd:1: expected 4 edge labels"), std::string::npos);
  EXPECT_NE(error_of("1 2 3 4\n5 6 x 8\n").find("input.pd:2:"), std::string::npos);
  EXPECT_NE(error_of("1 2 3\n").find("expected 4 edge labels"), std::string::npos);
  EXPECT_NE(error_of("pd:[[1,5,2,4,1],[3,1,4,6,1],[5,3,6,2,-1]]").find("disagree"), std::string::npos);
  // Two labels swapped in one crossing: a valid-looking code whose rotation is not planar.
  EXPECT_NE(error_of("PD[X[4, 2, 5, 1], X[8, 6, 1, 5], X[6, 3, 7, 4], X[2, 8, 3, 7]]").find("not planar"),
            std::string::npos);
  // Incoming under-strand at both ends of an edge.
  EXPECT_NE(error_of("pd:[[1,2,3,4],[1,4,3,2]]").find("disagree"), std::string::npos);
}

TEST(PdCode, RecognisesPdFilesAmongCurveFiles) {
  EXPECT_TRUE(looks_like_pd_code("0 8 1 7 1\n1 18 2 19 -1\n"));
  EXPECT_TRUE(looks_like_pd_code("PD[X[1,4,2,5]]"));
  EXPECT_TRUE(looks_like_pd_code("pd:[[1,2,3,4]]"));
  EXPECT_FALSE(looks_like_pd_code("0.0\t0.0\t0.0\n1.0\t0.0\t0.0\n"));
  EXPECT_FALSE(looks_like_pd_code("1 2 3\n4 5 6\n"));
}

TEST(PdCode, HardUnknotFilesParse) {
  TAUT_REQUIRE_SHARED(path, "hard_unknots_mit/D28.tsv");
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  const Diagram d = diagram_from_pd(parse_pd_code(ss.str(), path), path);
  EXPECT_EQ(d.crossing_count(), 28);
  EXPECT_EQ(d.component_count(), 1);
}

}  // namespace
}  // namespace taut::topology
