#pragma once
// Upper bound on the smooth ropelength of a polygon (Ashton et al. Sec. 5.3, Prop. 5.1):
// splice circle arcs of radius MinRad(v_i) into the corners, then bound the shortest
// doubly-critical chord of the smoothed C^{1,1} curve from below by subdividing the parameter
// square (branch and bound).
//
// For a sample pair at arc-length offsets s, t from a critical chord x on arcs of curvature at
// most k1, k2, |c(s) - d(t)|^2 <= |x|^2 + |x| (k1 s^2 + k2 t^2) + (s + t)^2 (the estimate in the
// proof of Prop. 5.1, kept general in scale), which gives a lower bound on |x| for every
// critical chord in a box. Boxes whose arcs turn by less than pi between the two ends hold no
// critical chord (Fenchel) and are dropped.

#include <string>

#include "taut/geom/link.hpp"

namespace taut::thickness {

struct SmoothBoundOptions {
  /// Stop when the certified lower bound on the shortest chord is within this relative distance
  /// of the shortest chord sampled (or of 2 min MinRad, beyond which chords do not matter).
  double accuracy = 1e-6;
  /// Give up refining after this many boxes (the bound stays valid, only looser).
  long max_boxes = 20'000'000;

  void validate() const;
  std::string to_string() const;
};

struct SmoothBoundReport {
  double length = 0;         ///< length of the smoothed curve
  double minrad_min = 0;     ///< its smallest radius of curvature (= the polygon's min MinRad)
  double chord_lower = 0;    ///< certified lower bound on the shortest doubly-critical chord
  double chord_sampled = 0;  ///< shortest chord seen among samples (an estimate from above)
  double thickness = 0;      ///< certified lower bound on the thickness of the smoothed curve
  double ropelength = 0;     ///< certified upper bound: length / thickness
  long boxes = 0;            ///< boxes examined
  bool converged = false;    ///< false when max_boxes stopped the refinement
};

SmoothBoundReport smooth_ropelength_bound(const geom::Link& link,
                                          const SmoothBoundOptions& options = {});

}  // namespace taut::thickness
