#pragma once
// The step schedule of the implicit (BDF2) grid solvers, fd and grid: start at a small
// fraction of dt_max, grow geometrically (BDF2 is stable for step ratios below 1 + sqrt 2),
// cap at dt_max, and land exactly on the output time without a sliver of a last step
// (when less than two steps remain, take two equal halves).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace adl {

struct StepSchedule {
  static constexpr double kFirstStepFraction = 1e-3;  // first step as a fraction of dt_max
  static constexpr double kGrowth = 1.2;              // largest ratio of successive steps
  // The most steps one run of fd or grid may take: a target that needs more is refused up
  // front (a larger dt_max or a nearer time), as sph_max_steps does for the SPH.
  static constexpr double kMaxSteps = 1e7;

  // At least this many steps take t to target (no step is longer than dt_max).
  static double predicted_steps(double t, double target, long steps, double dt_max) {
    return double(steps) + std::ceil(std::max(0.0, target - t) / dt_max);
  }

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
  // Throws std::runtime_error when reaching target from t needs more than kMaxSteps steps
  // (or target is not finite): the message names the solver, the predicted count and the
  // parameter (dt_max_name) that sets it.
  static void check_budget(const char* solver, double t, double target, long steps,
                           double dt_max, const char* dt_max_name) {
    char buf[512];
    if (!std::isfinite(target)) {
      std::snprintf(buf, sizeof buf, "%s: t~ = %g is not a time to advance to; allowed are finite times",
                    solver, target);
      throw std::runtime_error(buf);
    }
    const double n = predicted_steps(t, target, steps, dt_max);
    if (n <= kMaxSteps) return;
    std::snprintf(buf, sizeof buf,
                  "%s: reaching t~ = %g needs at least %.3g steps (%s = %g), more than the limit of "
                  "%.0f steps of one run; give a nearer time or a larger %s",
                  solver, target, n, dt_max_name, dt_max, kMaxSteps, dt_max_name);
    throw std::runtime_error(buf);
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
