#pragma once
// The atlas published as data (data/atlas/): one folder with each type's final curve as VECT
// (scaled to thickness 1/2, the tube of diameter 1 of Ashton et al.) and one CSV of the rows.
// Every figure of a shipped row is measured again from the very file shipped, so a test can
// re-measure the files and find the same numbers.

#include <string>
#include <vector>

#include "taut/atlas/store.hpp"
#include "taut/geom/link.hpp"

namespace taut::atlas {

/// Significant digits of the shipped curves' coordinates (a compact atlas whose Rop_p, measured
/// from the file, is the shipped one to 1e-9 and the run's to ~1e-10).
constexpr int kShippedDigits = 12;

struct ShippedRow {
  std::string name;   ///< the table's name (3_1, 6^3_2)
  std::string input;  ///< what the atlas was given (the name, a curve file, a catalog spec)
  std::string type;  ///< the shipped curve identified (topology::describe)
  int components = 0, vertices = 0, struts = 0, kinks = 0;
  double rop_p = 0;       ///< polygonal ropelength of the shipped curve
  double smooth_rop = 0;  ///< certified upper bound on the ropelength of its smoothing
  double residual = 0;    ///< the run's last residual (a measure of criticality)
  long steps = 0;
  double cpu_seconds = 0;  ///< CPU time of the run that made it
  std::string termination;
  bool type_preserved = false;  ///< the run's start and final curve had the same invariants
  std::string curve;            ///< the curve's file, relative to the folder: curves/NAME.vect
  std::string settings, command, machine, finished_at;
};

/// The figures measured from a curve: type, components, vertices, Rop_p, smooth bound, struts,
/// kinks (the other fields empty).
ShippedRow measure_shipped(const geom::Link& curve);

/// A row of the database with its final curve, made ready to ship: the curve scaled to
/// thickness 1/2 and rounded to kShippedDigits (`vect`), the row's figures measured from that
/// text. Throws std::invalid_argument for a row without a result (failed or refused) or made by
/// another strategy (its command could not be given).
struct ShippedCurve {
  ShippedRow row;
  std::string vect;
};
ShippedCurve ship(const Row& row, const geom::Link& final_curve);

/// The rows of a shipped atlas folder (DIR/atlas.csv), in its order. Throws io::ParseError
/// ("FILE:LINE: what was expected") for a missing or malformed file.
std::vector<ShippedRow> read_shipped(const std::string& dir);

/// Writes the curves into DIR/curves/ and merges the rows into DIR/atlas.csv (a row of the same
/// name is replaced, the other rows kept; sorted by name): the folder grows as an atlas run goes
/// on. Each file is written whole or not at all.
void write_shipped(const std::string& dir, const std::vector<ShippedCurve>& curves);

/// The database row of a shipped one (no run directory: its curve is the shipped file), so that an
/// atlas seeded with a shipped folder (`taut atlas --import DIR`) runs only the rows it lacks.
Row row_of_shipped(const ShippedRow& shipped);

}  // namespace taut::atlas
