#pragma once
// Triangle meshes (tubes around curves) as PLY (ASCII), OBJ and STL (ASCII) text.

#include <string>

#include "taut/geom/tube.hpp"

namespace taut::io {

enum class MeshFormat { ply, obj, stl };

/// From the extension (.ply, .obj, .stl); throws std::invalid_argument otherwise.
MeshFormat mesh_format_from_path(const std::string& path);

std::string write_ply(const geom::TriangleMesh& mesh);
std::string write_obj(const geom::TriangleMesh& mesh);
/// Facet normals from the vertex order (outward for tube_mesh).
std::string write_stl(const geom::TriangleMesh& mesh, const std::string& name = "taut");
std::string format_mesh(const geom::TriangleMesh& mesh, MeshFormat format);

/// Atomic write (temporary file, then rename); refuses to replace a file unless overwrite.
void write_mesh_file(const std::string& path, const geom::TriangleMesh& mesh, bool overwrite);

}  // namespace taut::io
