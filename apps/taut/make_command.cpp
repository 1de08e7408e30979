// `taut make SPEC -o FILE`: a start curve from the catalog, optionally resampled, written to a
// curve file (and identified, so the user sees what was made). Parsing and printing only.

#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "commands.hpp"
#include "taut/catalog/curve_spec.hpp"
#include "taut/geom/resample.hpp"
#include "taut/io/curve_file.hpp"
#include "taut/relax/relax.hpp"
#include "taut/io/parse_error.hpp"
#include "taut/thickness/thickness.hpp"
#include "taut/topology/identify.hpp"
#include "taut/topology/pd_code.hpp"

namespace taut::cli {
namespace {

struct MakeArgs {
  std::string spec, output, format;
  int vertices = 0;
  double per_unit_ropelength = 0;
  bool force = false, relax = false;
};

int run_make(const MakeArgs& a) {
  const std::string& spec = a.spec;
  geom::Link link;
  try {
    link = catalog::curve_of_spec(spec);
    if (a.relax) {  // the relaxation resamples (after opening close strands at the drawn resolution)
      relax::RelaxOptions o;
      o.vertices = a.vertices * link.component_count();
      relax::relax_curve(link, o);
    } else if (a.vertices > 0) {
      for (auto& c : link.components) c = geom::resample(c, a.vertices);
    }
    if (a.per_unit_ropelength > 0) {
      const auto r = thickness::measure_thickness(link);
      if (!(r.thickness > 0)) throw std::invalid_argument("the curve meets itself");
      link = geom::resample(link, a.per_unit_ropelength / r.thickness);
    }
    geom::validate_link(link);
  } catch (const io::ParseError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::invalid_argument& e) {
    std::cerr << "taut make: " << e.what() << "\n";
    return kExitBadInput;
  }
  const auto r = thickness::measure_thickness(link);
  std::string type = "?";
  try {
    type = topology::describe(topology::identify(link));
  } catch (const std::invalid_argument& e) {
    std::cerr << "taut make: " << spec << ": " << e.what() << "\n";
    return kExitBadInput;
  }
  try {
    const auto format =
        a.format.empty() ? io::format_from_path(a.output) : io::parse_format(a.format);
    io::write_curve_file(a.output, link, format, a.force);
  } catch (const std::exception& e) {
    std::cerr << "taut make: " << e.what() << "\n";
    return kExitBadInput;
  }
  fmt::print("wrote {}: {}, {} component{}, {} vertices, Rop_p {:.6f}\n", a.output, type,
             link.component_count(), link.component_count() == 1 ? "" : "s", link.vertex_count(),
             r.ropelength);
  return kExitOk;
}

}  // namespace

std::function<int()> add_make_command(CLI::App& app) {
  auto args = std::make_shared<MakeArgs>();
  CLI::App* cmd = app.add_subcommand(
      "make",
      "Write a start curve from the catalog: trefoil, figure-eight, unknot, hopf, "
      "borromean, torus:P,Q (torus knots and links), lissajous:NX,NY,NZ[,PX,PY,PZ], chains and necklaces of rings (chain:RINGS, necklace:RINGS), "
      "or any knot or link from its DT code (dt:4 6 2), PD code (pd:[[1,5,2,4],...]) or name (7_4, L6a4, "
      "6^3_2: from the Knot Atlas codes of the reference data)");
  cmd->add_option("spec", args->spec, catalog::curve_spec_help() + "; e.g. torus:3,4 or trefoil:200 (N vertices)")
      ->required();
  cmd->add_option("-o,--output", args->output, "Curve file to write (.vect, .tsv, .json)")
      ->required();
  cmd->add_option("--format", args->format, "Output format when the extension does not tell")
      ->check(CLI::IsMember({"vect", "tsv", "xyz", "txt", "csv", "json"}));
  cmd->add_option("--vertices", args->vertices, "Resample every component to this many vertices")
      ->check(CLI::Range(3, 100000000));
  cmd->add_option("--per-unit-ropelength", args->per_unit_ropelength,
                  "Resample to this many vertices per unit ropelength")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--relax", args->relax,
                "Relax the curve (as taut relax does: the tangent-point flow, every step certified an isotopy); "
                "with --vertices it ends with that many per component");
  cmd->add_flag("--force", args->force, "Replace an existing file");
  return [args] { return run_make(*args); };
}

}  // namespace taut::cli
