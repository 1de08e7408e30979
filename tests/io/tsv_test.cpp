#include <gtest/gtest.h>

#include <iostream>
#include <sstream>

#include "taut/io/curve_file.hpp"
#include "taut/io/parse_error.hpp"

namespace taut::io {
namespace {

TEST(Tsv, BlankLinesSeparateClosedComponents) {
  const auto link =
      read_tsv("0\t0\t0\n1\t0\t0\n0\t1\t0\n\n\n5 5 5\n6 5 5\n5 6 5\n5 5 6\n", "l.tsv");
  ASSERT_EQ(link.component_count(), 2);
  EXPECT_TRUE(link.components[0].closed);
  EXPECT_TRUE(link.components[1].closed);
  EXPECT_EQ(link.components[1].vertex_count(), 4);
  const auto again = read_tsv(write_tsv(link), "again.tsv");
  EXPECT_EQ(again.components[1].vertices, link.components[1].vertices);
}

TEST(Tsv, ReportsLineOfBadRow) {
  try {
    read_tsv("0 0 0\n1 0 0\n1 2\n", "bad.tsv");
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_EQ(std::string(e.what()), "bad.tsv:3: expected 3 coordinates 'x y z', found 2 fields");
  }
  EXPECT_THROW(read_tsv("", "empty.tsv"), ParseError);
  EXPECT_THROW(read_tsv("0 0 x\n", "x.tsv"), ParseError);
}

TEST(Tsv, ReadsWhatUsersHaveTheirClosedCurvesIn) {
  // The first vertex repeated at the end (KnotPlot, pyknotid): the same closed square, not a
  // zero-length edge ("repeats vertex 0").
  const auto repeated = read_tsv("0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 0\n", "r.xyz");
  ASSERT_EQ(repeated.components[0].vertex_count(), 4);
  EXPECT_NO_THROW(geom::validate_link(repeated));
  // CSV, and a UTF-8 byte-order mark before it.
  const auto csv = parse_curve("\xEF\xBB\xBF" "0,0,0\n1,0,0\n1,1,0\n0,1,0\n", CurveFormat::tsv, "k.csv");
  EXPECT_EQ(csv.components[0].vertices, repeated.components[0].vertices);
  // A triangle whose last vertex equals its first is still refused as degenerate (three
  // vertices are not dropped to two).
  EXPECT_EQ(read_tsv("0 0 0\n1 0 0\n0 0 0\n", "t.xyz").components[0].vertex_count(), 3);
}

TEST(CurveFile, FormatFromExtension) {
  EXPECT_EQ(format_from_path("pts.csv"), CurveFormat::tsv);
  EXPECT_EQ(format_from_path("a/b.vect"), CurveFormat::vect);
  EXPECT_EQ(format_from_path("k.TSV"), CurveFormat::tsv);
  EXPECT_EQ(format_from_path("3_1.txt"), CurveFormat::tsv);
  EXPECT_EQ(format_from_path("k.json"), CurveFormat::json);
  EXPECT_THROW(format_from_path("k.obj"), std::invalid_argument);
}

TEST(CurveFile, AnUnknownExtensionIsNamedOnceWithTheFormatsThatAreRead) {
  try {
    read_curve_file("knot.dat");
    FAIL() << "a .dat file was read";
  } catch (const ParseError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("knot.dat: cannot tell the format of a '.dat' file"), std::string::npos) << m;
    EXPECT_EQ(m.find("vect"), m.rfind("vect")) << "the format list twice: " << m;
  }
}

TEST(CurveFile, FormatOfTextWithoutAnExtension) {
  EXPECT_EQ(detect_format("VECT\n1 3 0\n"), CurveFormat::vect);
  EXPECT_EQ(detect_format("\xEF\xBB\xBF# made by hand\n\n  VECT 1 3 0"), CurveFormat::vect);
  EXPECT_EQ(detect_format(" {\"components\": []}"), CurveFormat::json);
  EXPECT_EQ(detect_format("[[0,0,0]]"), CurveFormat::json);
  EXPECT_EQ(detect_format("# x y z\n0 0 0\n"), CurveFormat::tsv);
  EXPECT_EQ(detect_format(""), CurveFormat::tsv);
}

TEST(CurveFile, DashReadsStandardInput) {
  std::istringstream in("0 0 0\n1 0 0\n1 1 0\n0 1 1\n");
  std::streambuf* saved = std::cin.rdbuf(in.rdbuf());
  const geom::Link link = read_curve_file("-");
  std::cin.rdbuf(saved);
  ASSERT_EQ(link.component_count(), 1);
  EXPECT_EQ(link.vertex_count(), 4);
  EXPECT_DOUBLE_EQ(link.components[0].vertices(3, 2), 1.0);
}

}  // namespace
}  // namespace taut::io
