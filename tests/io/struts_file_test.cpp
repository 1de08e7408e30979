#include "taut/io/struts_file.hpp"

#include <gtest/gtest.h>

#include "taut/catalog/builtin.hpp"
#include "taut/io/parse_error.hpp"

namespace taut::io {
namespace {

const char* kTwoStrutsOneKink =
    "STRUTS  # as final.struts\n"
    "2 1\n"
    "0 0 3 17 0.25 0.75 1 0.5\n"
    "\n"
    "0 0 9 20 0 1 1.0000001 0\n"
    "0 4 0.99 1e-3\n";

TEST(StrutsFile, ReadsStrutsAndKinks) {
  const StrutsFile f = read_struts(kTwoStrutsOneKink, "k.struts");
  ASSERT_EQ(f.struts.size(), 2u);
  ASSERT_EQ(f.kinks.size(), 1u);
  EXPECT_EQ(f.struts[0].edge_a, 3);
  EXPECT_EQ(f.struts[0].edge_b, 17);
  EXPECT_DOUBLE_EQ(f.struts[0].t, 0.75);
  EXPECT_DOUBLE_EQ(f.struts[1].length, 1.0000001);
  EXPECT_EQ(f.kinks[0].vertex, 4);
  EXPECT_DOUBLE_EQ(f.kinks[0].compression, 1e-3);
}

TEST(StrutsFile, RoundTripsExactly) {
  const StrutsFile f = read_struts(kTwoStrutsOneKink, "k.struts");
  const StrutsFile again = read_struts(write_struts(f), "again");
  ASSERT_EQ(again.struts.size(), 2u);
  EXPECT_EQ(again.struts[1].length, f.struts[1].length);
  EXPECT_EQ(again.kinks[0].minrad, f.kinks[0].minrad);
}

void expect_error(const std::string& text, int line, const std::string& part) {
  try {
    read_struts(text, "s.struts");
    FAIL() << "accepted: " << text;
  } catch (const ParseError& e) {
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

TEST(StrutsFile, ReportsBadInputWithFileAndLine) {
  expect_error("", 1, "'STRUTS' header");
  expect_error("VECT\n", 1, "'STRUTS' header");
  expect_error("STRUTS\n", 1, "NSTRUTS NKINKS");
  expect_error("STRUTS\n1\n", 2, "2 fields");
  expect_error("STRUTS\n-1 0\n", 2, "number of struts");
  expect_error("STRUTS\n2 0\n0 0 1 5 0 0 1 1\n", 3, "the counts say 2 struts");
  expect_error("STRUTS\n1 0\n0 0 1 5 0 0 1\n", 3, "8 fields");
  expect_error("STRUTS\n1 0\n0 0 1 5 0 1.5 1 1\n", 3, "[0, 1]");
  expect_error("STRUTS\n1 0\n0 0 1 5 0 0 nan 1\n", 3, "finite");
  expect_error("STRUTS\n1 0\n0 0 -1 5 0 0 1 1\n", 3, "an edge");
  expect_error("STRUTS\n0 1\n0 4 -1 0\n", 3, "MinRad >= 0");
}

TEST(StrutsFile, RefusesStrutsOfAnotherCurve) {
  const geom::Link trefoil = catalog::builtin_curve("trefoil:24");
  const StrutsFile ok = read_struts(kTwoStrutsOneKink, "k.struts");
  EXPECT_NO_THROW(check_struts_fit(ok, trefoil, "k.struts"));
  EXPECT_THROW(check_struts_fit(ok, catalog::builtin_curve("trefoil:12"), "k.struts"), ParseError);
  EXPECT_THROW(check_struts_fit(read_struts("STRUTS\n1 0\n1 0 1 5 0 0 1 1\n", "s"), trefoil, "s"), ParseError);
  EXPECT_THROW(check_struts_fit(read_struts("STRUTS\n0 1\n0 24 1 0\n", "s"), trefoil, "s"), ParseError);
}

}  // namespace
}  // namespace taut::io
