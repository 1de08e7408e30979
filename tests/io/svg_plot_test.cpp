#include "taut/io/svg_plot.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace taut::io {
namespace {

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

TEST(SvgPlot, ContactMapDrawsEachStrutTwiceBandsAndKinks) {
  ContactMap m;
  m.title = "a <test> & more";
  m.components = {{0, 0.5}, {0.5, 1}};
  m.struts = {{0.1, 0.6}, {0.3, 0.9}, {0.2, 0.7}};
  m.kinks = {0.25};
  const std::string svg = contact_map_svg(m);
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  EXPECT_EQ(count(svg, "<circle"), 6);  // (s, t) and (t, s)
  EXPECT_NE(svg.find("a &lt;test&gt; &amp; more"), std::string::npos);
  const auto bands = svg.substr(svg.find("class=\"components\""), svg.find("class=\"struts\"") - svg.find("class=\"components\""));
  EXPECT_EQ(count(bands, "<rect"), 2);
  const auto kinks = svg.substr(svg.find("class=\"kinks\""));
  EXPECT_EQ(count(kinks, "<rect"), 1);
  // The strut at (0.1, 0.6): x = 48 + 0.1 * 480, y = 48 + (1 - 0.6) * 480.
  EXPECT_NE(svg.find("cx=\"96.00\" cy=\"240.00\""), std::string::npos);
  // Ticks at quarters on both axes, labelled, and both axes named.
  const auto ticks = svg.substr(svg.find("class=\"ticks\""));
  EXPECT_EQ(count(ticks, "<line"), 10);
  EXPECT_EQ(count(ticks, ">0.25</text>"), 2);
  EXPECT_EQ(count(ticks, ">0.75</text>"), 2);
  EXPECT_NE(svg.find("arc length s"), std::string::npos);
  EXPECT_NE(svg.find("arc length t"), std::string::npos);
}

TEST(SvgPlot, LinePlotBreaksAtNonFiniteValuesAndShadesHighlights) {
  LinePlot p;
  p.title = "curvature";
  p.x = {0, 1, 2, 3, 4};
  p.y = {0.1, 0.5, std::nan(""), 0.2, 0.4};
  p.highlights = {{0.5, 1.5}};
  const std::string svg = line_plot_svg(p);
  const auto path = svg.substr(svg.find("class=\"curve\""));
  EXPECT_EQ(count(path, "M"), 2);
  EXPECT_EQ(count(path, "L"), 2);
  const auto shade = svg.substr(svg.find("class=\"highlights\""), svg.find("</g>") - svg.find("class=\"highlights\""));
  EXPECT_EQ(count(shade, "<rect"), 1);
}

}  // namespace
}  // namespace taut::io
