#pragma once
// One line of a CSV table (the reference tables of published values): its fields, double quotes
// around a field allowing commas ("" inside is a quote), a trailing CR dropped.

#include <string>
#include <vector>

namespace taut::io {

std::vector<std::string> csv_fields(const std::string& line);

}  // namespace taut::io
