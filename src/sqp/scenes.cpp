#include "taut/sqp/scenes.hpp"

#include <cmath>
#include <fmt/format.h>
#include <stdexcept>

namespace taut::sqp {

using fem::Vec3;

std::vector<std::string> adsorb_scene_names() {
  return {"sphere-coil", "tennis-ball", "rounded-cube", "equipotential", "genus2"};
}

namespace {

AdsorbOptions table1(double beta_min, double eta_pre, double eta, double eta_phi, double eps0, double xi) {
  AdsorbOptions o;
  o.thickness = 0.2;
  o.beta_max = 0.03;
  o.beta_min = beta_min;
  o.eta_pre = eta_pre;
  o.eta = eta;
  o.eta_phi = eta_phi;
  o.eps0 = eps0;
  o.xi = xi;
  return o;
}

}  // namespace

AdsorbScene adsorb_scene(const std::string& name, int elements) {
  AdsorbScene s;
  s.name = name;
  const double pi = M_PI;
  if (name == "sphere-coil") {
    s.description = "open curve coiling onto a sphere of radius 1.3 (Walker §5.1.1)";
    s.curve = fem::interpolate([pi](double t) { return Vec3(2, 0.1 * std::sin(10 * pi * t), 45 * t - 2); },
                               elements ? elements : 200, false);
    s.surface = std::make_unique<surface::Sphere>(Vec3::Zero(), 1.3);
    s.options = table1(1e-6, 10, 100, 1, 0.01, 0.2);
    s.options.pull_far_end = true;
    // 45 units of tube 2d wide on a sphere of area 21.2 cover 85 % of it: dragged down by one
    // end, the coil cannot pack that tightly without overlap, and with hard contacts step (1)
    // jams before the curve reaches the sphere. Walker's penalty (soft) winds the coil; step (2)
    // then goes on with hard contacts, which push its overlapping turns 2d apart.
    s.options.hard_contact = false;
    s.options.contact_after_penalty = true;
    // Guard contacts at half the tube's radius keep the turns from passing through each other
    // while the penalty winds them, so step (1) may pull the end 0.09 per iteration (just inside
    // the step bound d/2) instead of β_max = 0.03, which takes 1400 iterations for the end's 41.7
    // units (Walker's step (1): 434). Once the far end lands on the coil the guard
    // holds it (step (1) ends on the jam). The penalty stage of step (2) only has to attach and
    // spread the coil before the hard contacts space it: its stall rule is looser (1e-4 of the
    // merit over 5 iterations, which also ends the hard stage's tail: the bending energy then
    // ends 6e-5 of itself above a run to β < β_min, in 100 fewer iterations).
    s.options.guard_contact = 0.5;
    s.options.pre_beta_max = 0.09;
    s.options.stall_tolerance = 1e-4;
    s.options.stall_window = 5;
    s.paper_length = 45.055;
    s.paper_iterations_step1 = 434;
    s.paper_iterations_step2 = 587;
    s.paper_b_inf = 2.756e-7;
    s.paper_c_inf = 6.711e-6;
  } else if (name == "tennis-ball") {
    s.description = "closed curve on a sphere of radius 1.3: the tennis-ball pattern (Walker §5.1.2, eq. (75))";
    s.curve = fem::interpolate([pi](double t) {
      return Vec3(1.2 * std::cos(2 * pi * t), 1.2 * std::sin(2 * pi * t), 1.8 * std::sin(6 * pi * t));
    }, elements ? elements : 200, true);
    s.surface = std::make_unique<surface::Sphere>(Vec3::Zero(), 1.3);
    s.options = table1(1e-10, 100, 200, 1, 0.01, 0.2);
    s.paper_length = 23.401;
    s.paper_iterations_step1 = 21;
    s.paper_iterations_step2 = 356;
    s.paper_b_inf = 3.549e-8;
    s.paper_c_inf = 5.722e-7;
  } else if (name == "rounded-cube") {
    s.description = "closed curve on the rounded cube x^8 + y^8 + z^8 = 0.8^8 (Walker §5.1.3, eqs. (76), (77))";
    s.curve = fem::interpolate([pi](double t) {
      return Vec3(std::cos(2 * pi * t), std::sin(2 * pi * t), 1.2 * std::sin(8 * pi * t));
    }, elements ? elements : 400, true);
    s.surface = surface::rounded_cube();
    s.options = table1(1e-8, 10, 100, 20, 0.01, 0.02);
    // The strands pressed against the cube's rounded edges need a thicker penalty tube than
    // elsewhere to rest 2d apart (d_p ≈ 2.2d), and step 1 ends once its energy settles to 0.1 %:
    // the last nodes cannot follow the edges closer than 0.14 against the bending stiffness,
    // and the 250 iterations it spends there change nothing that step 2 does not redo.
    s.options.max_margin = 1.5;
    s.options.pre_stall_tolerance = 1e-3;
    s.paper_length = 20.635;
    s.paper_iterations_step1 = 61;
    s.paper_iterations_step2 = 266;
    s.paper_b_inf = 3.351e-5;
    s.paper_c_inf = 5.055e-4;
  } else if (name == "equipotential") {
    s.description = "closed curve on the equipotential surface of four charges (Walker §5.1.4, eqs. (78), (79))";
    s.curve = fem::interpolate([pi](double t) {
      return Vec3(1.8 * std::cos(2 * pi * t), 1.8 * std::sin(2 * pi * t), 1.5 * std::sin(8 * pi * t));
    }, elements ? elements : 200, true);
    s.surface = surface::equipotential();
    s.options = table1(1e-8, 10, 100, 10, 0.05, 0.2);
    s.paper_length = 27.316;
    s.paper_iterations_step1 = 28;
    s.paper_iterations_step2 = 348;
    s.paper_b_inf = 2.232e-6;
    s.paper_c_inf = 1.416e-4;
  } else if (name == "genus2") {
    s.description = "open curve on a genus-2 surface (Walker §5.1.5, eqs. (80), (81))";
    s.curve = fem::interpolate([pi](double t) {
      return Vec3(1.5 * std::cos(1.9 * pi * t), 1.5 * std::sin(1.9 * pi * t), 1.2 * std::sin(8 * pi * t));
    }, elements ? elements : 200, false);
    s.surface = surface::genus2();
    s.options = table1(1e-6, 10, 100, 50, 0.05, 0.2);
    s.paper_length = 21.807;
    s.paper_iterations_step1 = 38;
    s.paper_iterations_step2 = 342;
    s.paper_b_inf = 1.426e-4;
    s.paper_c_inf = 1.090e-3;
  } else {
    throw std::invalid_argument(fmt::format(
        "unknown scene '{}' (expected sphere-coil, tennis-ball, rounded-cube, equipotential or genus2)", name));
  }
  return s;
}

}  // namespace taut::sqp
