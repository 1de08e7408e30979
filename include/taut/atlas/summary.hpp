#pragma once
// The table of an atlas's rows (`taut atlas --summary`), optionally against published values.

#include <map>
#include <string>
#include <vector>

#include "taut/atlas/store.hpp"

namespace taut::atlas {

/// One published row: polygonal ropelength, the smooth ropelength where given (0: not), and
/// whether it counts in the comparison (rows marked doubtful or PAPER-INCONSISTENT are shown,
/// not counted).
struct Published {
  double rop_p = 0, rop = 0;
  bool counted = true;
};

/// Published values by type name from a CSV: either `knot,rop_p[,rop]` (lines starting with '#'
/// and that header skipped), or one with a header naming `type`, `rop_p` and optionally `rop`,
/// `thistlethwaite` (a second name for the row: L6a4 for 6^3_2), `confidence` and `note` (the
/// reference table ../shared/data/reference_values/ashton2011_ropelength.csv; quoted fields
/// allowed). Throws std::invalid_argument "FILE:LINE: ...".
std::map<std::string, Published> read_published(const std::string& path);

/// The rows as a table: format "text" (aligned columns), "csv" or "html". With published values
/// (matched by the knot type, mirror or not) more columns - published Rop_p, ours / published,
/// published Rop, our smooth bound / published Rop, whether ours is lower - and a last line
/// counting the counted rows within 1 % and 0.1 % (Rop_p), within 0.5 % and 0.1 % (the smooth
/// bound against Rop) and below the published Rop.
std::string summary_table(const std::vector<Row>& rows, const std::string& format,
                          const std::map<std::string, Published>& published);

}  // namespace taut::atlas
