#pragma once
// The inputs of an atlas run: curve files, folders of curve files, catalog names, each one job
// with a name that is unique within the atlas (the file's stem, or the catalog spec).

#include <string>
#include <vector>

namespace taut::atlas {

struct Job {
  std::string input;  ///< a curve file path or "builtin:..." / a catalog spec
  std::string name;   ///< unique key: file stem (folder/stem when stems clash) or the spec
};

/// Expands files, folders (their curve files .vect .tsv .xyz .txt .json, sorted by name, not
/// recursive) and curve names ("builtin:NAME[:N]", "torus:P,Q[:N]", "lissajous:...", "dt:CODE",
/// "pd:CODE", table names "7_4", "L6a4", "6^3_2": catalog/curve_spec.hpp) into jobs,
/// in order, without duplicates. Throws std::invalid_argument for a path that does not exist.
std::vector<Job> expand_inputs(const std::vector<std::string>& inputs);

/// The types of a published table that a selection names, in the table's order, by the table's
/// names (Rolfsen's: 3_1, 6^3_2; each a curve name of catalog/curve_spec.hpp): comma-separated
/// parts "knots", "links", "all", optionally with "<=N" or "<N" on the crossing number, e.g.
/// "knots<=10,links<=9". The table is a CSV with columns type, components and crossings (the
/// reference table ashton2011_ropelength.csv). Throws std::invalid_argument for a bad selection
/// ("expected ...") or an unreadable table.
std::vector<std::string> table_selection(const std::string& selection, const std::string& table_csv);

/// Whether a string names a curve (catalog, code or table name) rather than a file.
bool is_catalog_name(const std::string& input);

}  // namespace taut::atlas
