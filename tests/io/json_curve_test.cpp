#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "taut/io/curve_file.hpp"
#include "taut/io/parse_error.hpp"

namespace taut::io {
namespace {

TEST(JsonCurve, RoundTripsOpenAndClosedWithColours) {
  geom::Link link;
  link.components.push_back(geom::regular_polygon(5));
  link.components[0].colors.push_back({1, 0, 0, 1});
  geom::Component open = geom::regular_polygon(4, 3.0);
  open.closed = false;
  link.components.push_back(open);
  link.constraint_lines.push_back("# Constraint Plane 0 0 1 0");
  const auto again = read_json(write_json(link), "k.json");
  ASSERT_EQ(again.component_count(), 2);
  EXPECT_EQ(again.components[0].vertices, link.components[0].vertices);
  EXPECT_FALSE(again.components[1].closed);
  EXPECT_EQ(again.components[0].colors, link.components[0].colors);
  EXPECT_EQ(again.constraint_lines, link.constraint_lines);
}

TEST(JsonCurve, ErrorsNameLineOrField) {
  try {
    read_json("{\n\"components\": [\n  {\"vertices\": [[0,0,0],]}\n]}", "bad.json");
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_EQ(e.line(), 3) << e.what();
  }
  try {
    read_json(R"({"components": [{"vertices": [[0,0,0],[1,0]]}]})", "bad.json");
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("components[0].vertices[1]"), std::string::npos);
  }
  // A number beyond double's range: a ParseError at its line (the JSON library's out_of_range
  // escaped before and aborted measure and tighten).
  try {
    read_json("{\"components\": [\n {\"vertices\": [[0,0,0],[1,0,0],\n [1e999,1,0]]}]}", "big.json");
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_EQ(e.line(), 3) << e.what();
    EXPECT_NE(std::string(e.what()).find("1e999"), std::string::npos) << e.what();
  }
}

TEST(CurveFile, WriteRefusesToOverwriteAndLeavesNoTemporaryFile) {
  const auto dir = std::filesystem::temp_directory_path() / "taut-io-test";
  std::filesystem::create_directories(dir);
  const auto path = (dir / "k.vect").string();
  std::filesystem::remove(path);
  geom::Link link;
  link.components.push_back(geom::regular_polygon(6));
  write_curve_file(path, link, CurveFormat::vect);
  EXPECT_THROW(write_curve_file(path, link, CurveFormat::vect), std::runtime_error);
  EXPECT_EQ(read_curve_file(path).components[0].vertices, link.components[0].vertices);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp-taut"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace taut::io
