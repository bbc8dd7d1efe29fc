#include "app/session/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace adl::app {

std::string format_duration(double s) {
  char buf[48];
  if (s < 90) std::snprintf(buf, sizeof buf, "%.0f s", s);
  else if (s < 5400) std::snprintf(buf, sizeof buf, "%.0f min", s / 60);
  else if (s < 172800) std::snprintf(buf, sizeof buf, "%.1f h", s / 3600);
  else std::snprintf(buf, sizeof buf, "%.1f days", s / 86400);
  return buf;
}

ProgressBar::ProgressBar(bool quiet, double warn_after_s)
    : quiet_(quiet), enabled_(!quiet && isatty(STDERR_FILENO)), warn_after_s_(warn_after_s) {}

void ProgressBar::start(double t0, double t1, std::string label) {
  t0_ = t0, t1_ = t1, label_ = std::move(label);
  steps_ = 0;
  predicted_ = false;
  begin_ = last_ = std::chrono::steady_clock::now();
}

void ProgressBar::update(double t) {
  ++steps_;
  if (quiet_ || t1_ <= t0_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_ < std::chrono::milliseconds(250)) return;
  last_ = now;
  const double elapsed = std::chrono::duration<double>(now - begin_).count();
  if (!predicted_ && elapsed >= 0.3) predict(t, elapsed);
  if (enabled_) draw(t, elapsed);
}

void ProgressBar::predict(double t, double elapsed) {
  predicted_ = true;
  const double f = (t - t0_) / (t1_ - t0_);
  if (!(f > 0)) return;
  const double total = elapsed / f;
  if (total <= warn_after_s_) return;
  finish();
  std::fprintf(stderr, "%s: this run will take about %s (from the rate of its first %ld steps; "
               "--warn-wall sets the limit, --quiet silences this)\n", label_.c_str(),
               format_duration(total).c_str(), steps_);
  std::fflush(stderr);
}

void ProgressBar::draw(double t, double elapsed) {
  const double f = std::min(1.0, std::max(0.0, (t - t0_) / (t1_ - t0_)));
  const double left = f > 0 ? elapsed * (1 - f) / f : 0.0;
  const double rate = elapsed > 0 ? double(steps_) / elapsed : 0.0;
  std::fprintf(stderr, "\r%s: t~ = %-10.4g of %-8.4g %5.1f%%  steps %-8ld %8.0f steps/s  ETA %-8s",
               label_.c_str(), t, t1_, 100 * f, steps_, rate, format_duration(left).c_str());
  std::fflush(stderr);
  drawn_ = true;
}

void ProgressBar::finish() {
  if (drawn_) std::fprintf(stderr, "\r%*s\r", 100, "");
  std::fflush(stderr);
  drawn_ = false;
}

}  // namespace adl::app
