#include "taut/io/mesh_file.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <stdexcept>

#include "taut/io/curve_file.hpp"

namespace taut::io {

MeshFormat mesh_format_from_path(const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".ply") return MeshFormat::ply;
  if (ext == ".obj") return MeshFormat::obj;
  if (ext == ".stl") return MeshFormat::stl;
  throw std::invalid_argument(path + ": expected a mesh file name ending in .ply, .obj or .stl");
}

std::string write_ply(const geom::TriangleMesh& m) {
  std::string out = fmt::format(
      "ply\nformat ascii 1.0\ncomment written by taut\nelement vertex {}\nproperty double x\n"
      "property double y\nproperty double z\nelement face {}\nproperty list uchar int "
      "vertex_indices\nend_header\n",
      m.vertices.size(), m.triangles.size());
  for (const auto& v : m.vertices) out += fmt::format("{:.17g} {:.17g} {:.17g}\n", v.x(), v.y(), v.z());
  for (const auto& t : m.triangles) out += fmt::format("3 {} {} {}\n", t[0], t[1], t[2]);
  return out;
}

std::string write_obj(const geom::TriangleMesh& m) {
  std::string out = "# written by taut\n";
  for (const auto& v : m.vertices) out += fmt::format("v {:.17g} {:.17g} {:.17g}\n", v.x(), v.y(), v.z());
  for (const auto& t : m.triangles) out += fmt::format("f {} {} {}\n", t[0] + 1, t[1] + 1, t[2] + 1);
  return out;
}

std::string write_stl(const geom::TriangleMesh& m, const std::string& name) {
  std::string out = "solid " + name + "\n";
  for (const auto& t : m.triangles) {
    const geom::Vec3 &a = m.vertices[t[0]], &b = m.vertices[t[1]], &c = m.vertices[t[2]];
    geom::Vec3 n = (b - a).cross(c - a);
    if (n.norm() > 0) n.normalize();
    out += fmt::format(" facet normal {:.9g} {:.9g} {:.9g}\n  outer loop\n", n.x(), n.y(), n.z());
    for (const geom::Vec3* p : {&a, &b, &c})
      out += fmt::format("   vertex {:.17g} {:.17g} {:.17g}\n", p->x(), p->y(), p->z());
    out += "  endloop\n endfacet\n";
  }
  return out + "endsolid " + name + "\n";
}

std::string format_mesh(const geom::TriangleMesh& mesh, MeshFormat format) {
  switch (format) {
    case MeshFormat::ply: return write_ply(mesh);
    case MeshFormat::obj: return write_obj(mesh);
    case MeshFormat::stl: return write_stl(mesh);
  }
  return "";
}

void write_mesh_file(const std::string& path, const geom::TriangleMesh& mesh, bool overwrite) {
  write_file_atomically(path, format_mesh(mesh, mesh_format_from_path(path)), overwrite);
}

}  // namespace taut::io
