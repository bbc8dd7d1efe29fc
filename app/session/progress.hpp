#pragma once
// Progress on stderr for long headless runs (fd, sph, grid, run): simulated time t~, steps,
// the step rate and an estimate of the wall time left, redrawn in place at most 4 times a
// second. Drawn only when stderr is a terminal and not --quiet, so logs and pipes stay clean.
// Once the first steps have set a rate (after 0.3 s of wall time), a run whose predicted wall
// time exceeds the warning limit says so in one line ("this run will take about 2 h"), on a
// terminal or not (--quiet silences it too).
#include <chrono>
#include <string>

namespace adl::app {

class ProgressBar {
 public:
  // quiet: nothing at all; warn_after_s: the predicted wall time above which one line says so.
  explicit ProgressBar(bool quiet = false, double warn_after_s = 600);
  ~ProgressBar() { finish(); }
  bool enabled() const { return enabled_; }
  // A new stretch of simulated time from t0 to t1 (t~).
  void start(double t0, double t1, std::string label);
  // After a step, at simulated time t.
  void update(double t);
  // Clears the line (also at destruction).
  void finish();

 private:
  void draw(double t, double elapsed);
  void predict(double t, double elapsed);
  bool quiet_, enabled_;
  double warn_after_s_;
  bool drawn_ = false, predicted_ = false;
  double t0_ = 0, t1_ = 0;
  long steps_ = 0;
  std::string label_;
  std::chrono::steady_clock::time_point begin_, last_;
};

// "40 s", "12 min", "2.5 h", "3.1 days"
std::string format_duration(double seconds);

}  // namespace adl::app
