#pragma once
// The frames of the run so far, kept for the window's time slider (docs/window.md): the
// FrameData a frame was drawn from (re-drawn at the window's size when shown), one every
// `interval` t~. Bounded: when the frames exceed the byte budget or the frame cap, every
// second one is dropped and the interval doubles, so the whole run stays covered, ever
// more thinly.
#include <cstddef>
#include <vector>

#include "render/frame_data.hpp"

namespace adl::window {

// The heap bytes of a frame's arrays and strings (an estimate: capacities, not allocator
// overhead).
size_t frame_bytes(const render::FrameData& frame);

class FrameHistory {
 public:
  struct Entry {
    double t;  // t~
    render::FrameData frame;
    size_t bytes;
  };
  FrameHistory(size_t byte_budget, size_t max_frames, double interval);

  // Keeps the frame when it is at least `interval` after the last one kept; a time before
  // the last one (a new solver from t~ = 0) starts the history afresh.
  void offer(double t, const render::FrameData& frame);
  // Whether offer(t, ...) would keep a frame (or start afresh).
  bool due(double t) const;
  void clear();

  size_t size() const { return entries_.size(); }
  const Entry& at(size_t i) const { return entries_[i]; }
  // The index of the last frame at or before t (0 when all are later).
  size_t index_at_or_before(double t) const;
  // The frame d frames on from frame `from` (-1: the running state at live_t, whose
  // frame before is the last kept before live_t); -1 past the last one: live.
  long step(long from, int d, double live_t) const;
  size_t bytes() const { return bytes_; }
  double interval() const { return interval_; }
  size_t byte_budget() const { return byte_budget_; }
  size_t max_frames() const { return max_frames_; }

 private:
  void thin_out();

  size_t byte_budget_, max_frames_;
  double first_interval_, interval_;
  std::vector<Entry> entries_;
  size_t bytes_ = 0;
};

}  // namespace adl::window
