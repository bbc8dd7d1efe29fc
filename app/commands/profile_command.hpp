#pragma once
// The run commands of the profile solvers (fd, grid): one loop over the output times that
// writes <solver>_t<T>.csv, <solver>_summary.csv, <solver>.h5, its XDMF sidecar <solver>.xmf
// and, when asked, frames,
// the last PNG and a movie (--frames/--png/--movie).
#include <functional>
#include <string>
#include <vector>

#include "app/commands/commands.hpp"
#include "solver/core/params.hpp"
#include "solver/core/solver.hpp"

namespace adl::app {

struct ProfileCommand {
  std::string solver;                         // factory name (app/run.hpp)
  std::vector<std::string> summary_keys;      // diagnostics written per output time
  std::function<std::string(const Params&)> banner;  // optional first line
};

// Adds the run options to `app` (app/cli.hpp) and returns the run (app/commands/commands.hpp).
Runner define_profile_command(CLI::App& app, const ProfileCommand& command);

}  // namespace adl::app
