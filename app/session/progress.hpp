#pragma once
// A progress bar on stderr for long headless runs: simulated time, percentage and an
// estimate of the wall time left. Shown only when stderr is a terminal and not --quiet,
// so logs and pipes stay clean; redrawn at most 10 times a second.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>

namespace adl::app {

class ProgressBar {
 public:
  explicit ProgressBar(bool quiet = false) : enabled_(!quiet && isatty(STDERR_FILENO)) {}
  ~ProgressBar() { finish(); }
  bool enabled() const { return enabled_; }
  // A new stretch of simulated time from t0 to t1 (t~).
  void start(double t0, double t1, std::string label) {
    t0_ = t0, t1_ = t1, label_ = std::move(label);
    begin_ = last_ = std::chrono::steady_clock::now();
  }
  void update(double t) {
    if (!enabled_ || t1_ <= t0_) return;
    const auto now = std::chrono::steady_clock::now();
    if (now - last_ < std::chrono::milliseconds(100)) return;
    last_ = now;
    const double f = std::min(1.0, std::max(0.0, (t - t0_) / (t1_ - t0_)));
    const double elapsed = std::chrono::duration<double>(now - begin_).count();
    const double left = f > 0 ? elapsed * (1 - f) / f : 0.0;
    const int width = 30, filled = int(f * width);
    std::fprintf(stderr, "\r%s [%.*s%*s] %5.1f%%  t~ = %-10.4g  %.0f s left   ", label_.c_str(), filled,
                 "##############################", width - filled, "", 100 * f, t, left);
    std::fflush(stderr);
    drawn_ = true;
  }
  void finish() {
    if (drawn_) std::fprintf(stderr, "\r%*s\r", 80, "");
    drawn_ = false;
  }

 private:
  bool enabled_;
  bool drawn_ = false;
  double t0_ = 0, t1_ = 0;
  std::string label_;
  std::chrono::steady_clock::time_point begin_, last_;
};

}  // namespace adl::app
