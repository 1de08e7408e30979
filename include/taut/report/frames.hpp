#pragma once
// Frames of a run for the report's player: the curve at steps spread evenly over the run, at
// most `capacity` of them. When the recorder is full it drops every other frame and doubles the
// spacing (keeping the first frame, the start), so a run of unknown length ends with between
// capacity/2 and capacity frames. A negative step marks the start before step 0.
// Written as RUNDIR/frames.json ({"format": "taut-frames", "unit": ..., "frames": [{"step": n,
// "components": [{"closed": b, "points": [x0, y0, z0, x1, ...]}]}]}, 6 significant digits).

#include <string>
#include <vector>

#include "taut/geom/link.hpp"

namespace taut::report {

struct Frame {
  long step = 0;
  geom::Link curve;
};

class FrameRecorder {
 public:
  explicit FrameRecorder(int capacity = 120);
  /// Whether a curve offered at this step would be kept (to skip preparing it otherwise).
  bool wants(long step) const;
  /// Keeps the curve when wants(step).
  void offer(long step, const geom::Link& curve);
  /// Keeps the curve whatever the spacing (the last step of a run).
  void record(long step, const geom::Link& curve);
  const std::vector<Frame>& frames() const { return frames_; }
  long spacing() const { return spacing_; }
  /// frames.json; `unit` names the step counter ("step", "iteration", "outer iteration").
  std::string to_json(const std::string& unit) const;

 private:
  int capacity_;
  long spacing_ = 1;
  std::vector<Frame> frames_;
};

/// frames.json of a list of frames.
std::string frames_to_json(const std::vector<Frame>& frames, const std::string& unit);

/// The frames of what came before a run (a relaxation, numbered from 0) renumbered to negative
/// steps ending at -1, followed by the run's own frames.
std::vector<Frame> with_lead_in(const std::vector<Frame>& before, const std::vector<Frame>& run);

/// The frames of a frames.json file; std::invalid_argument naming the file when it is malformed.
std::vector<Frame> read_frames(const std::string& path, std::string* unit = nullptr);

}  // namespace taut::report
