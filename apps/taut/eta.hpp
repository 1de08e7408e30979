#pragma once
// Time-to-finish estimate of a tightening run against its stop rules, for the terminal line.

#include <cmath>
#include <deque>
#include <limits>
#include <string>
#include <utility>

#include <fmt/format.h>

namespace taut::cli {

class StopRuleEta {
 public:
  StopRuleEta(double stop_residual, long max_steps, double time_limit)
      : stop_residual_(stop_residual), max_steps_(max_steps), time_limit_(time_limit) {}

  /// Seconds until the first stop rule is expected to fire (+inf when unknown). The residual rule
  /// is extrapolated from the decay of the best residual so far over the recent samples.
  double update(long step, double wall, double cpu, double residual) {
    best_ = std::min(best_, residual);
    samples_.emplace_back(wall, std::log(std::max(best_, 1e-300)));
    if (samples_.size() > kWindow) samples_.pop_front();
    double eta = std::numeric_limits<double>::infinity();
    if (time_limit_ > 0) eta = std::max(time_limit_ - cpu, 0.0);
    if (step > 0 && wall > 0)
      eta = std::min(eta, std::max(static_cast<double>(max_steps_ - step), 0.0) * wall /
                              static_cast<double>(step));
    const auto& [w0, r0] = samples_.front();
    const double slope = wall > w0 ? (samples_.back().second - r0) / (wall - w0) : 0;
    if (slope < 0 && stop_residual_ > 0) {
      // How far the log residual still has to fall (<= 0), at the rate it is falling (< 0).
      const double to_fall = std::min(std::log(stop_residual_) - samples_.back().second, 0.0);
      eta = std::min(eta, to_fall / slope);
    }
    return eta;
  }

  static std::string format(double seconds) {
    if (!std::isfinite(seconds)) return "?";
    if (seconds < 100) return fmt::format("{:.0f}s", seconds);
    if (seconds < 6000) return fmt::format("{:.0f}min", seconds / 60);
    return fmt::format("{:.1f}h", seconds / 3600);
  }

 private:
  static constexpr size_t kWindow = 50;
  double stop_residual_;
  long max_steps_;
  double time_limit_;
  double best_ = std::numeric_limits<double>::infinity();
  std::deque<std::pair<double, double>> samples_;
};

}  // namespace taut::cli
