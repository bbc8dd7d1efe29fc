#pragma once
// Snapshots for exact restarts: /state/<array> datasets (each with unit, si_unit, to_si and
// description; flags and ids as integers) and /state scalar attributes of a SolverState, the full parameter table (/parameters), provenance (version,
// command line, scene) and the log of mid-run changes (/log, a dataset of strings; files
// before it held one attribute per entry, still read).
// Layout in docs/file-format.md.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "solver/core/params.hpp"
#include "solver/core/solver.hpp"

namespace adl::io {

struct LogEntry {
  double t_tilde;
  std::string text;
};

struct Snapshot {
  SolverState state;
  Params params;
  std::string scene;
  std::string command_line;
  std::vector<LogEntry> log;
  // The units of the run's t~ clock (those of the parameters when the solver started: a
  // mid-run change of ion_c or gamma_ad leaves them), in /clock; absent in older files.
  std::optional<TildeUnits> clock = std::nullopt;
  double t_tilde = 0;  // the solver's time (written as /clock t_tilde and t_yr)
};

void write_snapshot(const std::string& path, const Snapshot& snap);
// Throws std::runtime_error naming the file and what is wrong (missing group, bad value, ...).
Snapshot read_snapshot(const std::string& path);

}  // namespace adl::io
