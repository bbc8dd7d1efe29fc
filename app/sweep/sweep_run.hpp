#pragma once
// adlayer sweep, the local path: the plan's cases run as child processes of the adlayer
// binary (fork/exec, at most --jobs at once), each with its output in CASE/log.txt; then the
// summary CSV and the comparison figure.
#include <string>
#include <vector>

#include "app/sweep/sweep_plan.hpp"

namespace adl::app::sweep {

struct Outcome {
  int exit_status = -1;  // the case's exit status; 128 + N when killed by signal N
  double wall_s = 0;
  double start_s = 0;    // when it started, seconds after the sweep's first case
};

// Runs every case, at most `jobs` at once; prints one line per finished case.
std::vector<Outcome> run_local(const Plan& plan, int jobs);
// DIR/sweep_summary.csv: one row per case: case, folder, the swept values, exit_status,
// process_wall_s (the case's whole process), start_s and the last row of the case's <command>_summary.csv when it wrote one. Returns the
// path.
std::string write_summary(const Plan& plan, const std::vector<Outcome>& outcomes);
// DIR/sweep.png: `column` of the summary (its last row per case) against the first swept
// value, one line per combination of the other axes. Returns "" (and says why on stdout)
// when there is nothing to draw: no numeric first axis, or no case has the column.
std::string write_figure(const Plan& plan, const std::vector<Outcome>& outcomes,
                         const std::string& column);

}  // namespace adl::app::sweep
