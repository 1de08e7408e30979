#include "taut/io/mesh_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

namespace taut::io {
namespace {

geom::TriangleMesh tetrahedron() {
  geom::TriangleMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  m.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  return m;
}

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

TEST(MeshFile, ThreeFormats) {
  const auto m = tetrahedron();
  EXPECT_NEAR(geom::enclosed_volume(m), 1.0 / 6, 1e-15);
  const std::string ply = write_ply(m);
  EXPECT_NE(ply.find("element vertex 4\n"), std::string::npos);
  EXPECT_NE(ply.find("element face 4\n"), std::string::npos);
  EXPECT_NE(ply.find("3 1 2 3\n"), std::string::npos);
  const std::string obj = write_obj(m);
  EXPECT_EQ(count(obj, "\nv "), 4);
  EXPECT_NE(obj.find("f 2 3 4\n"), std::string::npos);  // 1-based
  const std::string stl = write_stl(m);
  EXPECT_EQ(count(stl, "facet normal"), 4);
  EXPECT_NE(stl.find("facet normal 0 0 -1"), std::string::npos);  // the base faces down, outward
  EXPECT_EQ(mesh_format_from_path("a/b.stl"), MeshFormat::stl);
  EXPECT_THROW(mesh_format_from_path("a.vect"), std::invalid_argument);
}

TEST(MeshFile, WritesAtomicallyAndRefusesToOverwrite) {
  const auto path = (std::filesystem::temp_directory_path() / ("taut-mesh-" + std::to_string(::getpid()) + ".obj")).string();
  std::filesystem::remove(path);
  write_mesh_file(path, tetrahedron(), false);
  EXPECT_TRUE(std::filesystem::exists(path));
  EXPECT_THROW(write_mesh_file(path, tetrahedron(), false), std::runtime_error);
  EXPECT_NO_THROW(write_mesh_file(path, tetrahedron(), true));
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace taut::io
