#pragma once
// One grammar for the curves every command takes (measure, identify, tighten, make, plot, atlas):
//
//   FILE                  a curve file: .vect, .tsv/.xyz/.txt/.csv, .json (or --format); a file
//                         holding a PD code is that knot or link
//   -                     a curve on standard input (its format from the text)
//   NAME[:N], builtin:NAME[:N]
//                         a curve of the catalog: trefoil, figure-eight, circle, unknot, hopf,
//                         hopf-loose, borromean, torus:P,Q, lissajous:NX,NY,NZ[,PX,PY,PZ]
//   dt:CODE               a knot from its Dowker-Thistlethwaite code ("dt:4 6 2")
//   pd:CODE, PD[X[...]]   a knot or link from its PD code
//   7_4, L6a4, 6^3_2      a knot or link of the tables by name (Rolfsen, Thistlethwaite, or the
//                         Rolfsen name of a link), drawn from its Knot Atlas PD code in the
//                         reference data folder (knot_atlas_gpl/: its codes are GPL and stay
//                         there; see docs/file-formats.md)
//
// An existing file wins over a name ("trefoil" in the working folder is read as a file).

#include <optional>
#include <string>

#include "taut/geom/link.hpp"
#include "taut/topology/pd_code.hpp"

namespace taut::catalog {

struct CurveSpecOptions {
  /// "vect", "tsv" (xyz, txt, csv), "json", or "" for the file's extension (the text for "-").
  std::string format;
  /// The folder holding knot_atlas_gpl/ for names; "" is $TAUT_SHARED/data, else ../shared/data.
  std::string reference_data;
};

/// The reference data folder names are looked up in (options' or the default above).
std::string reference_data_dir(const CurveSpecOptions& options = {});

/// True for a table name: "7_4", "10_132", "L6a4", "L11n459", "6^3_2", "0^2_1".
bool is_table_name(const std::string& spec);

/// True for a spec that names a curve rather than a file: builtin:, a catalog name, dt:, pd:,
/// PD[...], a table name.
bool is_curve_name(const std::string& spec);

/// The diagram a spec gives, when it gives one (pd:, PD[...], dt:, a table name, a file holding a
/// PD code); nullopt for curves. Throws io::ParseError ("FILE:LINE: ...") or std::invalid_argument.
std::optional<topology::PdCode> diagram_of_spec(const std::string& spec, const CurveSpecOptions& options = {});

/// The curve a spec gives (validated; diagrams drawn by curve_from_pd). Throws io::ParseError for
/// files and codes, std::invalid_argument for names and formats.
geom::Link curve_of_spec(const std::string& spec, const CurveSpecOptions& options = {});

/// One line for help texts: the forms a curve argument takes.
std::string curve_spec_help();

}  // namespace taut::catalog
