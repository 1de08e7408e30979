#include "taut/catalog/curve_spec.hpp"

#include <gtest/gtest.h>

#include <tuple>
#include <vector>

#include <filesystem>
#include <fstream>

#include "support/shared_data.hpp"
#include "support/temp_dir.hpp"
#include "taut/io/parse_error.hpp"
#include "taut/topology/identify.hpp"

namespace taut::catalog {
namespace {

namespace fs = std::filesystem;

TEST(CurveSpec, TableNamesAreTold) {
  for (const char* name : {"3_1", "10_132", "L6a4", "L11n459", "6^3_2", "0^2_1"}) EXPECT_TRUE(is_table_name(name)) << name;
  for (const char* name : {"trefoil", "3_1.vect", "L6", "dt:4 6 2", "torus:2,5", "3-1", ""})
    EXPECT_FALSE(is_table_name(name)) << name;
}

TEST(CurveSpec, CatalogNamesWithOrWithoutThePrefixAndCodes) {
  EXPECT_EQ(curve_of_spec("trefoil:90").vertex_count(), 90);
  EXPECT_EQ(curve_of_spec("builtin:trefoil:90").vertex_count(), 90);
  EXPECT_EQ(curve_of_spec("torus:2,5").component_count(), 1);
  EXPECT_EQ(topology::identify(curve_of_spec("dt:4 6 2")).type.value_or(""), "3_1");
  EXPECT_EQ(topology::identify(curve_of_spec("pd:[[1,5,2,4],[3,1,4,6],[5,3,6,2]]")).type.value_or(""), "3_1");
  EXPECT_FALSE(diagram_of_spec("trefoil").has_value());
  EXPECT_TRUE(diagram_of_spec("dt:4 6 2").has_value());
  EXPECT_THROW(curve_of_spec("pd:[[1,5,2]]"), io::ParseError);
  EXPECT_THROW(curve_of_spec("no-such-file.vect"), io::ParseError);
}

TEST(CurveSpec, AnExistingFileWinsOverAName) {
  const fs::path dir = test::fresh_dir("curve-spec");
  fs::create_directories(dir);
  const fs::path file = dir / "trefoil";
  std::ofstream(file) << "0 0 0\n1 0 0\n1 1 0\n0 1 1\n";
  EXPECT_EQ(curve_of_spec(file.string(), {"tsv", ""}).vertex_count(), 4);
  fs::remove_all(dir);
}

TEST(CurveSpec, NamesAreDrawnFromTheAtlasCodes) {
  TAUT_REQUIRE_SHARED(knots, "knot_atlas_gpl/PD4Knots.m");
  const CurveSpecOptions options{"", test::shared_dir() + "/data"};
  for (const char* name : {"7_4", "10_132", "L6a4", "6^3_2", "L11n459"}) {
    const geom::Link link = curve_of_spec(name, options);
    const auto id = topology::identify(link);
    const auto& candidates = id.candidates;
    const std::string want = std::string(name) == "L6a4" ? "6^3_2" : name;
    EXPECT_TRUE(std::any_of(candidates.begin(), candidates.end(), [&](const auto& c) { return c.name == want; }))
        << name << ": " << topology::describe(id);
  }
  EXPECT_THROW(curve_of_spec("11_1", options), std::invalid_argument);  // knots up to 10 crossings
  // Rolfsen's link names through the reference table's thistlethwaite column (6^2_1 = L6a3, the
  // three-component 6^3_1 = L6a5).
  if (!test::shared_data("reference_values/ashton2011_ropelength.csv").empty()) {
    for (const auto& [rolfsen, atlas, components] :
         std::vector<std::tuple<std::string, std::string, int>>{{"6^2_1", "L6a3", 2}, {"6^3_1", "L6a5", 3}}) {
      const geom::Link link = curve_of_spec(rolfsen, options);
      EXPECT_EQ(link.component_count(), components) << rolfsen;
      const auto id = topology::identify(link);
      EXPECT_TRUE(std::any_of(id.candidates.begin(), id.candidates.end(), [&](const auto& c) { return c.name == atlas; }))
          << rolfsen << ": " << topology::describe(id);
    }
  }
  try {
    curve_of_spec("7_4", {"", "/no/such/folder"});
    FAIL() << "a name without the reference data";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("TAUT_SHARED"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace taut::catalog
