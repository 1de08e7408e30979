#pragma once
// The adsorption scenes of Walker §5.1 with the parameters of Table 1: the initial curves of
// §5.1.1 and eqs. (75), (76), (78), (80), their surfaces, and the figures the paper reports.

#include <memory>
#include <string>
#include <vector>

#include "taut/fem/p2_curve.hpp"
#include "taut/sqp/adsorb.hpp"
#include "taut/surface/surface.hpp"

namespace taut::sqp {

struct AdsorbScene {
  std::string name;
  std::string description;
  fem::P2Curve curve;
  std::unique_ptr<surface::Surface> surface;
  AdsorbOptions options;
  /// What Walker reports: the initial length, iterations of steps (1)/(2) (Table 1) and the
  /// constraint errors of the figure captions.
  double paper_length = 0;
  int paper_iterations_step1 = 0, paper_iterations_step2 = 0;
  double paper_b_inf = 0, paper_c_inf = 0;
};

/// sphere-coil, tennis-ball, rounded-cube, equipotential, genus2.
std::vector<std::string> adsorb_scene_names();

/// The scene with the given name and `elements` elements (0: the paper's count). Throws
/// std::invalid_argument for an unknown name.
AdsorbScene adsorb_scene(const std::string& name, int elements = 0);

}  // namespace taut::sqp
