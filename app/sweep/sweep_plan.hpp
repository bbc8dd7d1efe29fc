#pragma once
// adlayer sweep: the grid (Cartesian product) of parameter sets, one case per combination
// (docs/cli.md, "Sweeps"). The plan is what runs locally (sweep_run.cpp) and what the emitted
// Slurm job array and GNU parallel task list run on a cluster: the same command lines.
#include <string>
#include <utility>
#include <vector>

namespace adl::app::sweep {

// --set NAME=V1,V2,...: one swept parameter and its values as given.
struct Axis {
  std::string name;
  std::vector<std::string> values;
};

struct Case {
  size_t index = 0;
  std::vector<std::pair<std::string, std::string>> values;  // name, value (one per axis)
  std::string folder;                                       // under the sweep's --out
  std::vector<std::string> argv;                            // the full command line, program first
};

struct Plan {
  std::vector<Axis> axes;
  std::string program;                 // the adlayer binary (absolute)
  std::vector<std::string> command;    // after "--": COMMAND [its options]
  std::string out_dir;
  std::vector<Case> cases;
};

// "alpha0=0.25,1,4" -> an Axis; every value is checked with the parameter table (Params::assign)
// and refused with its message (UsageError "--set: ...").
Axis parse_axis(const std::string& spec);
// The cases in row-major order (the last axis varies fastest); the command must not set
// --out (the sweep gives each case its folder) nor --set a swept name.
Plan make_plan(std::vector<Axis> axes, std::vector<std::string> command, const std::string& out_dir,
               const std::string& program);
// "003_alpha0=0.25_ion_c=3e-16": the case's index and values, characters other than
// [A-Za-z0-9.+-=] replaced by '_'.
std::string folder_name(size_t index, size_t count,
                        const std::vector<std::pair<std::string, std::string>>& values);
// One case's command line as a shell line, every word single-quoted where needed.
std::string shell_line(const std::vector<std::string>& argv);

// The Slurm job array: DIR/sweep.slurm (#SBATCH --array=0-(n-1); task i runs line i+1 of
// DIR/sweep_cases.txt) and the cases file; returns the script's path.
std::string emit_slurm(const Plan& plan, const std::string& time_limit);
// The GNU parallel task list DIR/sweep_tasks.txt: one command line per case
// (`parallel --jobs N < sweep_tasks.txt`); returns its path.
std::string emit_parallel(const Plan& plan);

}  // namespace adl::app::sweep
