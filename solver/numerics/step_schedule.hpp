#pragma once
// The step schedule of the implicit (BDF2) grid solvers, fd and grid: start at a small
// fraction of dt_max, grow geometrically (BDF2 is stable for step ratios below 1 + sqrt 2),
// cap at dt_max, and land exactly on the output time without a sliver of a last step
// (when less than two steps remain, take two equal halves).
#include <algorithm>
#include <cmath>

namespace adl {

struct StepSchedule {
  static constexpr double kFirstStepFraction = 1e-3;  // first step as a fraction of dt_max
  static constexpr double kGrowth = 1.2;              // largest ratio of successive steps

  // The next step from t toward target; *last_of_interval is set when this step or the
  // next one ends the interval.
  static double next(double t, double target, long steps, double dt_prev, double dt_max,
                     double growth = kGrowth, bool* last_of_interval = nullptr) {
    double dt = steps == 0 ? kFirstStepFraction * dt_max : std::min(dt_max, growth * dt_prev);
    const double remaining = target - t;
    const bool ending = 2.0 * dt > remaining;
    if (dt >= remaining) dt = remaining;
    else if (ending) dt = 0.5 * remaining;
    if (last_of_interval) *last_of_interval = ending;
    return dt;
  }
  static bool reached(double t, double target) {
    return t >= target - 1e-13 * std::max(1.0, target);
  }
  // Rounding of the summed steps: a time within 1e-13 (relative) of the target is the target.
  static double snap(double t, double target) {
    return std::abs(t - target) < 1e-13 * std::max(1.0, target) ? target : t;
  }
};

}  // namespace adl
