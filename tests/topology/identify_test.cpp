#include "taut/topology/identify.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>
#include <iostream>
#include <sstream>

#include "support/shared_data.hpp"
#include "taut/catalog/builtin.hpp"
#include "taut/geom/resample.hpp"
#include "taut/io/curve_file.hpp"
#include "taut/topology/pd_code.hpp"
#include "taut/topology/table_build.hpp"

namespace taut::topology {
namespace {

namespace fs = std::filesystem;

bool has_candidate(const Identification& id, const std::string& name) {
  return std::any_of(id.candidates.begin(), id.candidates.end(),
                     [&](const Candidate& c) { return c.name == name; });
}

Identification identify_pd(const std::string& code) {
  return identify(diagram_from_pd(parse_pd_code(code, "test"), "test"));
}

TEST(Identify, SmallKnotsAndLinksWithChirality) {
  const Identification right = identify_pd("pd:[[1,5,2,4],[3,1,4,6],[5,3,6,2]]");
  EXPECT_EQ(right.type, "3_1");
  EXPECT_EQ(right.mirror, true);  // the Atlas 3_1 is the left-handed one
  const Identification left = identify_pd("pd:[[1,4,2,5],[3,6,4,1],[5,2,6,3]]");
  EXPECT_EQ(left.type, "3_1");
  EXPECT_EQ(left.mirror, false);
  const Identification fig8 = identify_pd("PD[X[4, 2, 5, 1], X[8, 6, 1, 5], X[6, 3, 7, 4], X[2, 7, 3, 8]]");
  EXPECT_EQ(fig8.type, "4_1");
  EXPECT_EQ(fig8.mirror, std::nullopt);  // amphichiral
  const Identification hopf = identify_pd("PD[X[4, 1, 3, 2], X[2, 3, 1, 4]]");
  EXPECT_EQ(hopf.type, "2^2_1");
  EXPECT_EQ(hopf.candidates.at(0).table_name, "L2a1");
  EXPECT_EQ(hopf.linking_numbers, std::vector<int>{-1});
  const Identification hopf_curve = identify(catalog::builtin_curve("hopf:40"));
  EXPECT_EQ(hopf_curve.type, "2^2_1");
  EXPECT_EQ(identify_pd("pd:[]").type, "0_1");
}

TEST(Identify, KnotsTheInvariantsCannotSeparateGetAllCandidates) {
  // 10_25 and 10_56 share the HOMFLY-PT polynomial; the Atlas diagram of 10_25 has 10 crossings.
  TAUT_REQUIRE_SHARED(path, "knot_atlas_gpl/PD4Knots.m");
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string code;
  for (const NamedCode& nc : named_pd_codes(ss.str(), "Knot"))
    if (nc.name == "10_25") code = nc.code;
  ASSERT_FALSE(code.empty());
  const Identification id = identify_pd(code);
  EXPECT_FALSE(id.type.has_value());
  EXPECT_TRUE(has_candidate(id, "10_25"));
  EXPECT_TRUE(has_candidate(id, "10_56"));
}

// Trefoils one after the other as a Gauss code, with the signs of each one's crossings.
Diagram trefoils(const std::vector<int>& signs) {
  Diagram d;
  d.components.emplace_back();
  for (size_t k = 0; k < signs.size(); ++k) {
    const int c = 3 * static_cast<int>(k);
    for (const auto& [crossing, over] : std::vector<std::pair<int, bool>>{
             {c, true}, {c + 1, false}, {c + 2, true}, {c, false}, {c + 1, true}, {c + 2, false}})
      d.components[0].push_back({crossing, over});
    for (int i = 0; i < 3; ++i) d.signs.push_back(signs[k]);
  }
  return d;
}

Diagram two_trefoils(int second_sign) { return trefoils({1, second_sign}); }

TEST(Identify, CompositeKnotsAreNamedByTheirPrimeFactors) {
  const Identification granny = identify(two_trefoils(1));
  EXPECT_EQ(granny.crossings, 6);
  const Identification trefoil = identify_pd("pd:[[1,5,2,4],[3,1,4,6],[5,3,6,2]]");
  EXPECT_EQ(granny.homfly, trefoil.homfly * trefoil.homfly);
  const Identification square = identify(two_trefoils(-1));
  ASSERT_TRUE(granny.type.has_value()) << describe(granny);
  ASSERT_TRUE(square.type.has_value()) << describe(square);
  // The granny is two trefoils of one hand (which, follows the Atlas diagram's chirality), the square
  // knot one of each.
  EXPECT_TRUE(*granny.type == "3_1 # 3_1" || *granny.type == "3_1* # 3_1*") << *granny.type;
  EXPECT_EQ(*square.type, "3_1 # 3_1*");
  EXPECT_FALSE(square.mirror.has_value());
  // The mirror image of the granny has the other hand.
  Diagram mirror = two_trefoils(1);
  for (int& sign : mirror.signs) sign = -sign;
  const Identification other = identify(mirror);
  ASSERT_TRUE(other.type.has_value());
  EXPECT_NE(*other.type, *granny.type);
  // Three factors.
  const Identification triple = identify(trefoils({1, 1, -1}));
  ASSERT_TRUE(triple.type.has_value()) << describe(triple);
  EXPECT_TRUE(*triple.type == "3_1 # 3_1 # 3_1*" || *triple.type == "3_1 # 3_1* # 3_1*") << *triple.type;
}

// Without HOMFLY-PT (a diagram beyond its limits) the Jones polynomial comes from the Kauffman
// bracket, and with the Alexander polynomial it names the type and its chirality.
TEST(Identify, WithoutHomflyTheBracketsJonesDecides) {
  IdentifyOptions no_homfly;
  no_homfly.homfly.max_crossings = 0;
  for (const char* code : {"pd:[[1,5,2,4],[3,1,4,6],[5,3,6,2]]", "pd:[[1,4,2,5],[3,6,4,1],[5,2,6,3]]"}) {
    const Identification with = identify_pd(code);
    const Identification without = identify(diagram_from_pd(parse_pd_code(code, "t"), "t"), no_homfly);
    EXPECT_FALSE(without.homfly_known);
    ASSERT_TRUE(without.jones_known) << without.jones_error;
    EXPECT_EQ(without.jones, with.jones);
    EXPECT_EQ(without.type, with.type);
    ASSERT_TRUE(without.mirror.has_value()) << code;  // Jones sees the hand, Alexander does not
    EXPECT_EQ(without.mirror, with.mirror);
  }
}

TEST(Identify, APrimeKnotIsNotMistakenForAComposite) {
  const Identification five_two = identify_pd("PD[X[1, 5, 2, 4], X[3, 9, 4, 8], X[5, 1, 6, 10], X[7, 3, 8, 2], X[9, 7, 10, 6]]");
  EXPECT_EQ(five_two.type.value_or(""), "5_2");
}

TEST(Identify, TightCc0FilesAreTheirTypes) {
  const std::vector<std::pair<std::string, std::string>> files{
      {"3_1.tsv", "3_1"}, {"4_1.tsv", "4_1"}, {"5_1.tsv", "5_1"}, {"2_2_1.tsv", "2^2_1"}};
  for (const auto& [file, type] : files) {
    TAUT_REQUIRE_SHARED(path, "tight_cc0/" + file);
    const Identification id = identify(io::read_curve_file(path));
    EXPECT_EQ(id.type, type) << file << ": " << describe(id);
  }
}

TEST(Identify, AllStickKnotsAreTheirTypeOrAmongTheCandidates) {
  TAUT_REQUIRE_SHARED(dir, "stick_knots_mit/mseq_knots_le10");
  int named = 0, ambiguous = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string type = entry.path().stem().string();
    const Identification id = identify(io::read_curve_file(entry.path().string()));
    EXPECT_TRUE(has_candidate(id, type)) << type << ": " << describe(id);
    if (id.type) {
      EXPECT_EQ(*id.type, type);
      ++named;
    } else {
      ++ambiguous;
    }
  }
  EXPECT_EQ(named + ambiguous, 249);
  // Only the HOMFLY-PT pairs 5_1/10_132, 8_8/10_129, 8_16/10_156 (when no small diagram is
  // seen), 10_25/10_56 and 10_40/10_103 may stay ambiguous.
  EXPECT_LE(ambiguous, 10);
}

TEST(Identify, HardUnknotsAreUnknots) {
  TAUT_REQUIRE_SHARED(dir, "hard_unknots_mit");
  IdentifyOptions options;
  options.homfly.cpu_seconds = 5;
  options.homfly.memory_bytes = std::size_t{256} << 20;
  int checked = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() != ".tsv") continue;
    std::ifstream in(entry.path());
    std::stringstream ss;
    ss << in.rdbuf();
    const Diagram d = diagram_from_pd(parse_pd_code(ss.str(), entry.path().string()), entry.path().string());
    const Identification id = identify(d, options);
    EXPECT_EQ(id.type, "0_1") << entry.path() << ": " << describe(id) << " " << id.homfly_error;
    ++checked;
  }
  EXPECT_EQ(checked, 21);
}

TEST(Identify, RotationsAndResamplingsGiveTheSameAnswer) {
  TAUT_REQUIRE_SHARED(path, "starts/trefoil150.vect");
  const geom::Link start = io::read_curve_file(path);
  const Identification reference = identify(start);
  ASSERT_EQ(reference.type, "3_1");
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> vertices(40, 400);
  for (int k = 0; k < 100; ++k) {
    const Eigen::Matrix3d R = Eigen::Quaterniond::UnitRandom().toRotationMatrix();
    geom::Link moved;
    moved.components.push_back(geom::resample(start.components[0], vertices(rng)));
    moved.components[0].vertices = moved.components[0].vertices * R.transpose();
    const Identification id = identify(moved);
    EXPECT_EQ(id.type, reference.type) << k;
    EXPECT_EQ(id.mirror, reference.mirror) << k;
    EXPECT_TRUE(same_type(id, reference)) << k;
  }
}

TEST(Identify, SameTypeSeesAMirrorImage) {
  const geom::Link t = catalog::builtin_curve("trefoil:80");
  geom::Link m = t;
  m.components[0].vertices.col(2) *= -1;
  const Identification a = identify(t), b = identify(m);
  EXPECT_EQ(a.type, b.type);
  EXPECT_NE(a.mirror, b.mirror);
  EXPECT_FALSE(same_type(a, b));
  EXPECT_TRUE(same_type(a, identify(t)));
}

}  // namespace
}  // namespace taut::topology

namespace taut::topology {
namespace {

// Every named PD code of the Atlas (250 knots, 1424 links up to 11 crossings) is identified as
// its own name, or as a candidate set containing it.
TEST(Identify, EveryAtlasCodeIsItsOwnType) {
  TAUT_REQUIRE_SHARED(knots, "knot_atlas_gpl/PD4Knots.m");
  TAUT_REQUIRE_SHARED(links, "knot_atlas_gpl/PD4Links.m");
  int checked = 0, named = 0, links_up_to_9 = 0, links_up_to_9_named = 0;
  for (const auto& [path, kind] : {std::pair{knots, std::string("Knot")}, std::pair{links, std::string("Link")}}) {
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    for (const NamedCode& nc : named_pd_codes(ss.str(), kind)) {
      const Identification id = identify_pd(nc.code);
      const bool found = std::any_of(id.candidates.begin(), id.candidates.end(),
                                     [&](const Candidate& c) { return c.table_name == nc.name; });
      EXPECT_TRUE(found) << nc.name << ": " << describe(id);
      ++checked;
      named += id.type.has_value();
      if (kind == "Link" && nc.crossings <= 9) {
        ++links_up_to_9;
        links_up_to_9_named += id.type.has_value();
      }
    }
  }
  EXPECT_EQ(checked, 250 + 1424);
  EXPECT_GT(links_up_to_9, 100);
  // Most types are named outright; the rest are HOMFLY-PT twins listed as candidates.
  EXPECT_GT(named, checked * 8 / 10);
  RecordProperty("named", named);
  RecordProperty("links_up_to_9_named", links_up_to_9_named);
  std::cout << "named " << named << " of " << checked << "; links <= 9 crossings named "
            << links_up_to_9_named << " of " << links_up_to_9 << "\n";
}

}  // namespace
}  // namespace taut::topology
