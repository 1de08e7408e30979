#include <gtest/gtest.h>

#include "taut/io/curve_file.hpp"
#include "taut/io/parse_error.hpp"

namespace taut::io {
namespace {

const char* kTwoComponents = R"(VECT # header comment
# Constraint Fixed 0 0 0 vertex 0
2 7 2
-4 3   # a closed square, an open path
1 1
0 0 0  1 0 0  1 1 0  0 1 0
# comment between vertices
0 0 1  1 0 1
2 2 2
1 0 0 1
0 1 0 1
)";

TEST(Vect, ReadsComponentsColoursAndConstraintLines) {
  const auto link = read_vect(kTwoComponents, "two.vect");
  ASSERT_EQ(link.component_count(), 2);
  EXPECT_TRUE(link.components[0].closed);
  EXPECT_FALSE(link.components[1].closed);
  EXPECT_EQ(link.components[0].vertex_count(), 4);
  EXPECT_EQ(link.components[1].vertex(2), geom::Vec3(2, 2, 2));
  ASSERT_EQ(link.components[1].colors.size(), 1u);
  EXPECT_EQ(link.components[1].colors[0], (geom::Color{0, 1, 0, 1}));
  ASSERT_EQ(link.constraint_lines.size(), 1u);
  EXPECT_EQ(link.constraint_lines[0], "# Constraint Fixed 0 0 0 vertex 0");
}

TEST(Vect, RoundTripsExactly) {
  const auto link = read_vect(kTwoComponents, "two.vect");
  const auto again = read_vect(write_vect(link), "again.vect");
  ASSERT_EQ(again.component_count(), 2);
  for (int k = 0; k < 2; ++k) {
    EXPECT_EQ(again.components[k].vertices, link.components[k].vertices);
    EXPECT_EQ(again.components[k].closed, link.components[k].closed);
    EXPECT_EQ(again.components[k].colors, link.components[k].colors);
  }
  EXPECT_EQ(again.constraint_lines, link.constraint_lines);
}

void expect_error(const std::string& text, int line, const std::string& fragment) {
  try {
    read_vect(text, "bad.vect");
    FAIL() << "no error for: " << text;
  } catch (const ParseError& e) {
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind("bad.vect:", 0), 0u) << e.what();
  }
}

TEST(Vect, ReportsBadInputWithFileAndLine) {
  expect_error("", 1, "'VECT' header");
  expect_error("VECTOR\n", 1, "'VECT' header");
  expect_error("VECT\n1 3 0\n-3\n0\n0 0 0\n1 0 0\n", 6, "truncated");
  expect_error("VECT\n1 4 0\n-3\n0\n0 0 0 1 0 0 0 1 0 5 5 5\n", 2, "header says 4 vertices");
  expect_error("VECT\n1 3 0\n-3\n0\n0 0 0\n1 nan 0\n0 1 0\n", 6, "finite");
  expect_error("VECT\n1 3 0\n-3\n0\n0 0 0\n1 inf 0\n0 1 0\n", 6, "finite");
  expect_error("VECT\n1 3 0\n-3\n0\n0 0 0\n1 \x01\xff 0\n0 1 0\n", 6, "\\x01\\xff");
  expect_error("VECT\n1 999999999999 0\n", 2, "number of vertices");
  expect_error("VECT\n1 3 0\n0\n0\n0 0 0 1 0 0 0 1 0\n", 3, "non-zero");
  expect_error("VECT\n1 3 2\n-3\n2\n0 0 0 1 0 0 0 1 0 1 1 1 1\n", 5, "truncated");
  expect_error("VECT\n1 3 0\n-3\n0\n0 0 0 1 0 0 0 1 0\nextra\n", 6, "end of file");
}

// plCurve writes colour counts Geomview does not define (its tight 8_8: 360 colours on 523
// vertices): the curve is read, its colours dropped, and a note says so.
TEST(Vect, ReadsOddColourCountsWithANote) {
  const geom::Link link = read_vect("VECT\n2 7 3\n-3 -4\n2 1\n0 0 0 1 0 0 0 1 0\n0 0 1 1 0 1 1 1 1 0 1 1\n"
                              "1 1 1 1 1 1 1 1 0 1 0 1\n",
                              "plcurve.vect");
  ASSERT_EQ(link.vertex_count(), 7);
  EXPECT_TRUE(link.components[0].colors.empty());
  ASSERT_EQ(link.components[1].colors.size(), 1u);
  ASSERT_EQ(link.reading_notes.size(), 1u);
  EXPECT_NE(link.reading_notes[0].find("plcurve.vect:4: polyline 0 has 2 colours for 3 vertices"), std::string::npos)
      << link.reading_notes[0];
  EXPECT_TRUE(read_vect(kTwoComponents, "x").reading_notes.empty());
}

}  // namespace
}  // namespace taut::io
