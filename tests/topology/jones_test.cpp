#include "taut/topology/jones.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "support/shared_data.hpp"
#include "taut/topology/homfly.hpp"
#include "taut/topology/pd_code.hpp"
#include "taut/topology/table_build.hpp"

namespace taut::topology {
namespace {

Diagram from_pd(const std::string& code) { return diagram_from_pd(parse_pd_code(code, "test"), "test"); }

std::string jones_text(const Diagram& d) {
  const auto v = jones_polynomial(d);
  return v ? v->to_string("t", 2) : "none";
}

TEST(Jones, SmallKnotsAndLinks) {
  // The right trefoil (t + t^3 - t^4), its mirror, the figure-eight, the Hopf link, the unknot
  // with a kink, two split circles.
  EXPECT_EQ(jones_text(from_pd("pd:[[1,5,2,4],[3,1,4,6],[5,3,6,2]]")), "t + t^3 - t^4");
  EXPECT_EQ(jones_text(from_pd("pd:[[1,4,2,5],[3,6,4,1],[5,2,6,3]]")), "-t^-4 + t^-3 + t^-1");
  EXPECT_EQ(jones_text(from_pd("PD[X[4, 2, 5, 1], X[8, 6, 1, 5], X[6, 3, 7, 4], X[2, 7, 3, 8]]")),
            "t^-2 - t^-1 + 1 - t + t^2");
  const Diagram hopf = from_pd("PD[X[4, 1, 3, 2], X[2, 3, 1, 4]]");
  EXPECT_EQ(jones_polynomial(hopf), jones_from_homfly(homfly_polynomial(hopf)));
  EXPECT_EQ(jones_text(from_pd("pd:[[1,1,2,2]]")), "1");
  Diagram circles;
  circles.components = {{}, {}};
  EXPECT_EQ(jones_polynomial(circles), jones_from_homfly(homfly_polynomial(circles)));
}

TEST(Jones, AgreesWithHomflyOnEveryAtlasCode) {
  TAUT_REQUIRE_SHARED(knots, "knot_atlas_gpl/PD4Knots.m");
  TAUT_REQUIRE_SHARED(links, "knot_atlas_gpl/PD4Links.m");
  int compared = 0;
  for (const auto& [file, kind] : {std::pair{knots, "Knot"}, std::pair{links, "Link"}}) {
    std::ifstream in(file);
    std::stringstream text;
    text << in.rdbuf();
    for (const auto& nc : named_pd_codes(text.str(), kind)) {
      const Diagram d = from_pd(nc.code);
      ASSERT_EQ(jones_polynomial(d), jones_from_homfly(homfly_polynomial(d))) << nc.name;
      ++compared;
    }
  }
  EXPECT_GT(compared, 1600);
}

TEST(Jones, GivesUpBeyondItsStateLimit) {
  std::string error;
  EXPECT_FALSE(jones_polynomial(from_pd("PD[X[4, 2, 5, 1], X[8, 6, 1, 5], X[6, 3, 7, 4], X[2, 7, 3, 8]]"), 1, &error));
  EXPECT_NE(error.find("more than 1 pairings"), std::string::npos) << error;
}

}  // namespace
}  // namespace taut::topology
