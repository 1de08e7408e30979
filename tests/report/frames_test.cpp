#include "taut/report/frames.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace taut::report {
namespace {

geom::Link segment_at(double x) {
  geom::Link l;
  geom::Component c;
  c.closed = false;
  c.vertices.resize(2, 3);
  c.vertices << x, 0, 0, x, 1, 0.123456789;
  l.components.push_back(c);
  return l;
}

TEST(FrameRecorder, KeepsAtMostItsCapacitySpreadEvenlyAndTheStart) {
  FrameRecorder r(10);
  r.record(-1, segment_at(-1));
  for (long step = 1; step <= 1000; ++step)
    if (r.wants(step)) r.offer(step, segment_at(static_cast<double>(step)));
  r.record(1000, segment_at(1000));
  const auto& f = r.frames();
  ASSERT_GE(f.size(), 5u);
  EXPECT_LE(f.size(), 10u);
  EXPECT_EQ(f.front().step, -1);
  EXPECT_EQ(f.back().step, 1000);
  // Between the start and the last step, the frames are on the final spacing and in order.
  for (size_t i = 1; i < f.size(); ++i) {
    EXPECT_GT(f[i].step, f[i - 1].step);
    if (i + 1 < f.size()) EXPECT_EQ(f[i].step % r.spacing(), 0) << f[i].step;
  }
  EXPECT_GE(r.spacing(), 100);
}

TEST(FrameRecorder, JsonRoundTripsToSixDigits) {
  FrameRecorder r(4);
  r.record(0, segment_at(0.5));
  r.record(7, segment_at(2.25));
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / "taut-frames-test.json";
  std::ofstream(path) << r.to_json("iteration");
  std::string unit;
  const auto frames = read_frames(path.string(), &unit);
  EXPECT_EQ(unit, "iteration");
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[1].step, 7);
  ASSERT_EQ(frames[1].curve.component_count(), 1);
  EXPECT_FALSE(frames[1].curve.components[0].closed);
  EXPECT_NEAR(frames[1].curve.components[0].vertices(1, 2), 0.123456789, 1e-5);
  EXPECT_NE(frames[1].curve.components[0].vertices(1, 2), 0.123456789);  // rounded
  std::ofstream(path) << "{\"format\": \"something else\"}";
  EXPECT_THROW(read_frames(path.string()), std::invalid_argument);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace taut::report
