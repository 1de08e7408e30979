// `taut mesh FILE -o OUT.{ply,obj,stl}`: a watertight tube around each component. Parsing and
// printing only.

#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <optional>

#include "commands.hpp"
#include "curve_input.hpp"
#include "taut/catalog/curve_spec.hpp"
#include "taut/geom/tube.hpp"
#include "taut/io/mesh_file.hpp"
#include "taut/thickness/thickness.hpp"

namespace taut::cli {
namespace {

struct MeshArgs {
  std::string input, format, output;
  std::optional<double> radius;  // none: the curve's thickness
  int sides = 16;
  bool force = false;
};

int run_mesh(const MeshArgs& a) {
  const auto loaded = load_curve_or_report(a.input, a.format);
  if (!loaded) return kExitBadInput;
  // --radius: a positive size of the curve's own scale, or nothing (the curve's thickness).
  if (a.radius && !(*a.radius > 0 && *a.radius <= geom::kLargestCoordinate)) {
    std::cerr << "taut mesh: --radius expects a positive number up to 1e30 (or none: the curve's thickness)\n";
    return kExitBadInput;
  }
  geom::TubeOptions o;
  o.sides = a.sides;
  o.radius = a.radius.value_or(0);
  if (!a.radius) {
    const auto r = thickness::measure_thickness(*loaded);
    if (!(r.thickness > 0)) {
      std::cerr << a.input << ": the curve meets itself (thickness 0); give --radius\n";
      return kExitBadInput;
    }
    o.radius = r.thickness;
  }
  if (!options_valid_or_report("mesh", o)) return kExitBadInput;
  try {
    const auto mesh = geom::tube_mesh(*loaded, o);
    io::write_mesh_file(a.output, mesh, a.force);
    fmt::print("wrote {}: {} vertices, {} triangles, tube radius {:.6g}, volume {:.6g}\n", a.output,
               mesh.vertices.size(), mesh.triangles.size(), o.radius, geom::enclosed_volume(mesh));
  } catch (const std::exception& e) {
    std::cerr << "taut mesh: " << e.what() << "\n";
    return kExitBadInput;
  }
  return kExitOk;
}

}  // namespace

std::function<int()> add_mesh_command(CLI::App& app) {
  auto args = std::make_shared<MeshArgs>();
  CLI::App* cmd = app.add_subcommand(
      "mesh", "Write a watertight tube around each component (PLY, OBJ or STL by extension), "
              "for rendering and 3D printing");
  cmd->add_option("input", args->input, catalog::curve_spec_help())->required();
  cmd->add_option("-o,--output", args->output, "Mesh file: .ply, .obj or .stl")->required();
  cmd->add_option("--format", args->format, "Input format when the extension does not tell")
      ->check(CLI::IsMember({"vect", "tsv", "xyz", "txt", "csv", "json"}));
  cmd->add_option("--radius", args->radius, "Tube radius (default: the curve's thickness)");
  cmd->add_option("--sides", args->sides, "Points around each ring")->capture_default_str();
  cmd->add_flag("--force", args->force, "Replace an existing file");
  return [args] { return run_mesh(*args); };
}

}  // namespace taut::cli
