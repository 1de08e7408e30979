// A program outside the taut tree, built against an installed taut.
#include <iostream>
#include <taut/thickness/thickness.hpp>

int main() {
  taut::geom::Link link;
  link.components.push_back(taut::geom::regular_polygon(200));
  const auto r = taut::thickness::measure_thickness(link);
  std::cout << "ropelength " << r.ropelength << "\n";
  return r.ropelength > 6.28 && r.ropelength < 6.29 ? 0 : 1;
}
