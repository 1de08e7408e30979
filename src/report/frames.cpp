#include "taut/report/frames.hpp"

#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "curve_json.hpp"

namespace taut::report {

FrameRecorder::FrameRecorder(int capacity) : capacity_(capacity) {
  if (capacity < 2) throw std::invalid_argument("FrameRecorder: capacity must be at least 2");
}

bool FrameRecorder::wants(long step) const { return step % spacing_ == 0; }

void FrameRecorder::offer(long step, const geom::Link& curve) {
  if (wants(step)) record(step, curve);
}

void FrameRecorder::record(long step, const geom::Link& curve) {
  if (!frames_.empty() && frames_.back().step == step) frames_.pop_back();
  frames_.push_back({step, curve});
  if (static_cast<int>(frames_.size()) < capacity_) return;
  spacing_ *= 2;
  std::vector<Frame> kept;
  for (size_t i = 0; i < frames_.size(); ++i)  // the first frame (the start) stays
    if (i == 0 || frames_[i].step % spacing_ == 0) kept.push_back(std::move(frames_[i]));
  frames_ = std::move(kept);
}

std::string FrameRecorder::to_json(const std::string& unit) const { return frames_to_json(frames_, unit); }

std::string frames_to_json(const std::vector<Frame>& list, const std::string& unit) {
  nlohmann::json frames = nlohmann::json::array();
  for (const Frame& f : list) frames.push_back({{"step", f.step}, {"components", detail::components_json(f.curve)}});
  return nlohmann::json{{"format", "taut-frames"}, {"unit", unit}, {"frames", frames}}.dump() + "\n";
}

std::vector<Frame> with_lead_in(const std::vector<Frame>& before, const std::vector<Frame>& run) {
  std::vector<Frame> out;
  if (!before.empty()) {
    const long last = before.back().step;
    for (const Frame& f : before) out.push_back({f.step - last - 1, f.curve});
  }
  out.insert(out.end(), run.begin(), run.end());
  return out;
}

std::vector<Frame> read_frames(const std::string& path, std::string* unit) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(path + ": cannot be read");
  std::vector<Frame> out;
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    if (j.value("format", "") != "taut-frames")
      throw std::invalid_argument("expected \"format\": \"taut-frames\"");
    if (unit) *unit = j.value("unit", "step");
    for (const auto& f : j.at("frames")) {
      Frame frame;
      frame.step = f.at("step").get<long>();
      for (const auto& c : f.at("components")) {
        const auto points = c.at("points").get<std::vector<double>>();
        if (points.size() % 3 != 0)
          throw std::invalid_argument("a component's points are not triples");
        geom::Component comp;
        comp.closed = c.at("closed").get<bool>();
        comp.vertices.resize(static_cast<Eigen::Index>(points.size() / 3), 3);
        for (size_t i = 0; i < points.size(); ++i)
          comp.vertices(static_cast<Eigen::Index>(i / 3), static_cast<Eigen::Index>(i % 3)) =
              points[i];
        frame.curve.components.push_back(std::move(comp));
      }
      out.push_back(std::move(frame));
    }
  } catch (const std::exception& e) {
    throw std::invalid_argument(path + ": " + e.what());
  }
  return out;
}

}  // namespace taut::report
