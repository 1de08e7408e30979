#pragma once
// The table of an atlas's rows (`taut atlas --summary`), optionally against published values.

#include <map>
#include <string>
#include <vector>

#include "taut/atlas/store.hpp"

namespace taut::atlas {

/// Published polygonal ropelengths by knot name from a CSV `knot,rop_p[,rop]` (lines starting
/// with '#' and the header are skipped). Throws std::invalid_argument "FILE:LINE: ...".
std::map<std::string, double> read_published(const std::string& path);

/// The rows as a table: format "text" (aligned columns), "csv" or "html". With published values
/// (matched by the knot type, mirror or not) two more columns, published Rop_p and ours /
/// published, and a last line counting the knots within 1 % and 0.1 %.
std::string summary_table(const std::vector<Row>& rows, const std::string& format,
                          const std::map<std::string, double>& published);

}  // namespace taut::atlas
