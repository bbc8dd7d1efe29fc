// The time slider's memory (window/frame_history.hpp): frames kept one per interval, within
// the byte budget and the frame cap by thinning (every second dropped, the interval doubled)
// so the whole run stays covered; the slider's steps back and on from live.
#include <gtest/gtest.h>

#include <cmath>

#include "window/frame_history.hpp"

namespace {
using adl::render::FrameData;
using adl::window::FrameHistory;
using adl::window::frame_bytes;

// A frame with one series of n points (its size grows with n).
FrameData frame_of(size_t n) {
  FrameData f;
  f.title = "test";
  f.panels.resize(1);
  f.panels[0].series.resize(1);
  f.panels[0].series[0].x.assign(n, 1.0);
  f.panels[0].series[0].y.assign(n, 2.0);
  return f;
}

constexpr double kTimeTolerance = 1e-12;  // times are sums of steps

TEST(ViewHistory, FrameBytesCountTheArrays) {
  const size_t small = frame_bytes(frame_of(10)), large = frame_bytes(frame_of(1010));
  EXPECT_EQ(large - small, 1000 * 2 * sizeof(double));  // x and y of 1000 more points
}

TEST(ViewHistory, KeepsOneFramePerInterval) {
  FrameHistory h(size_t(1) << 30, 1000, 0.02);
  for (int i = 0; i <= 100; ++i) h.offer(0.01 * i, frame_of(10));  // steps of 0.01 t~
  ASSERT_EQ(h.size(), 51u);  // t~ = 0, 0.02, ..., 1
  for (size_t i = 0; i < h.size(); ++i) EXPECT_NEAR(h.at(i).t, 0.02 * double(i), kTimeTolerance);
}

TEST(ViewHistory, StaysWithinItsBudgetCoveringTheWholeRun) {
  const size_t one = frame_bytes(frame_of(1000));
  FrameHistory h(20 * one, 1000, 0.01);  // room for 20 frames
  const int steps = 1000;
  for (int i = 0; i <= steps; ++i) {
    h.offer(0.01 * i, frame_of(1000));
    ASSERT_LE(h.bytes(), 20 * one) << "over the budget at step " << i;
  }
  EXPECT_GE(h.size(), 10u);  // thinned by halves: between half and all of the budget
  EXPECT_LE(h.size(), 20u);
  EXPECT_NEAR(h.at(0).t, 0.0, kTimeTolerance);             // the start kept
  // the interval doubled by each thinning, the frames evenly spaced by it (the latest of a
  // thinning may be closer to the one before), the last within an interval of the end
  const double interval = h.interval();
  EXPECT_NEAR(std::log2(interval / 0.01), std::round(std::log2(interval / 0.01)), 1e-9);
  EXPECT_GT(interval, 0.01);
  for (size_t i = 1; i + 1 < h.size(); ++i) EXPECT_NEAR(h.at(i).t - h.at(i - 1).t, interval, 1e-9) << i;
  EXPECT_GT(h.at(h.size() - 1).t, 10.0 - interval);
}

TEST(ViewHistory, FrameCapThinsLikeTheBudget) {
  FrameHistory h(size_t(1) << 40, 8, 1.0);
  for (int i = 0; i <= 100; ++i) h.offer(double(i), frame_of(1));
  EXPECT_LE(h.size(), 8u);
  EXPECT_NEAR(h.at(0).t, 0.0, kTimeTolerance);
  EXPECT_GT(h.at(h.size() - 1).t, 100.0 - h.interval());
}

TEST(ViewHistory, StepsBackFromLiveAndOnToLive) {
  FrameHistory h(size_t(1) << 30, 1000, 0.1);
  for (int i = 0; i <= 10; ++i) h.offer(0.1 * i, frame_of(1));  // the live state is t~ = 1
  EXPECT_EQ(h.step(-1, -1, 1.0), 9);   // back from live: the frame before the running state
  EXPECT_EQ(h.step(-1, +1, 1.0), -1);  // on from live: live
  EXPECT_EQ(h.step(9, +1, 1.0), 10);
  EXPECT_EQ(h.step(10, +1, 1.0), -1);  // past the last: live
  EXPECT_EQ(h.step(0, -1, 1.0), 0);    // the first stays
  EXPECT_EQ(h.index_at_or_before(0.55), 5u);
}

TEST(ViewHistory, ANewSolverStartsAfresh) {
  FrameHistory h(size_t(1) << 30, 1000, 0.1);
  for (int i = 0; i <= 5; ++i) h.offer(0.1 * i, frame_of(1));
  h.offer(0.0, frame_of(1));  // a time before the last: a new run from t~ = 0
  ASSERT_EQ(h.size(), 1u);
  EXPECT_NEAR(h.at(0).t, 0.0, kTimeTolerance);
}

}  // namespace
