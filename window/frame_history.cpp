#include "window/frame_history.hpp"

#include <algorithm>

namespace adl::window {
namespace {
size_t text_bytes(const std::string& s) { return s.capacity(); }
template <class T>
size_t array_bytes(const std::vector<T>& v) {
  return v.capacity() * sizeof(T);
}
size_t axis_bytes(const render::Axis& a) { return text_bytes(a.title); }
}  // namespace

size_t frame_bytes(const render::FrameData& f) {
  size_t n = sizeof(f) + text_bytes(f.title) + text_bytes(f.hud_title) + array_bytes(f.panels);
  for (const auto& p : f.panels) {
    n += text_bytes(p.title) + axis_bytes(p.x) + axis_bytes(p.y) + array_bytes(p.shaded) +
         text_bytes(p.shaded_label) + array_bytes(p.series) + array_bytes(p.notes);
    for (const auto& s : p.series)
      n += text_bytes(s.label) + array_bytes(s.x) + array_bytes(s.y) + array_bytes(s.flags);
    for (const auto& note : p.notes) n += text_bytes(note);
  }
  const auto& strip = f.particles;
  n += text_bytes(strip.title) + axis_bytes(strip.x) + array_bytes(strip.shaded) + array_bytes(strip.rows);
  for (const auto& r : strip.rows) {
    n += text_bytes(r.label) + array_bytes(r.z) + array_bytes(r.flags) + array_bytes(r.trails);
    for (const auto& t : r.trails) n += array_bytes(t);
  }
  n += array_bytes(f.hud) + array_bytes(f.log);
  for (const auto& h : f.hud) n += text_bytes(h.key) + text_bytes(h.value);
  for (const auto& l : f.log) n += text_bytes(l);
  return n;
}

FrameHistory::FrameHistory(size_t byte_budget, size_t max_frames, double interval)
    : byte_budget_(byte_budget),
      max_frames_(std::max<size_t>(max_frames, 4)),
      first_interval_(interval),
      interval_(interval) {}

void FrameHistory::clear() {
  entries_.clear();
  bytes_ = 0;
  interval_ = first_interval_;
}

bool FrameHistory::due(double t) const {
  // a time before the last (a new solver) or an interval after it (within a rounding)
  return entries_.empty() || t < entries_.back().t || t >= entries_.back().t + interval_ * (1 - 1e-6);
}

void FrameHistory::offer(double t, const render::FrameData& frame) {
  if (!due(t)) return;
  if (!entries_.empty() && t < entries_.back().t) clear();
  const size_t b = frame_bytes(frame);
  entries_.push_back({t, frame, b});
  bytes_ += b;
  while (entries_.size() > 2 && (bytes_ > byte_budget_ || entries_.size() > max_frames_)) thin_out();
}

// Every second frame dropped (the first and the latest kept), the interval doubled.
void FrameHistory::thin_out() {
  std::vector<Entry> kept;
  kept.reserve(entries_.size() / 2 + 2);
  bytes_ = 0;
  for (size_t i = 0; i < entries_.size(); ++i)
    if (i % 2 == 0 || i + 1 == entries_.size()) {
      bytes_ += entries_[i].bytes;
      kept.push_back(std::move(entries_[i]));
    }
  entries_ = std::move(kept);
  interval_ *= 2;
}

long FrameHistory::step(long from, int d, double live_t) const {
  if (entries_.empty()) return -1;
  const long n = long(entries_.size());
  if (from < 0) {
    if (d >= 0) return -1;
    long i = long(index_at_or_before(live_t));
    if (entries_[size_t(i)].t >= live_t - 1e-12 && i > 0) --i;  // the live state itself
    return std::max(0L, i + d + 1);
  }
  if (from + d >= n) return -1;
  return std::max(0L, from + d);
}

size_t FrameHistory::index_at_or_before(double t) const {
  const auto it = std::upper_bound(entries_.begin(), entries_.end(), t,
                                   [](double v, const Entry& e) { return v < e.t; });
  return it == entries_.begin() ? 0 : size_t(it - entries_.begin()) - 1;
}

}  // namespace adl::window
