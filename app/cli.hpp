#pragma once
// Shared command-line handling of the commands, on CLI11 (docs/cli.md):
//   --set NAME=VALUE (repeatable; validated by the parameter table, Params::assign)
//   --times T1,T2,... (t~; a "yr" suffix means years, e.g. 5.65e4yr)   --out DIR   --quiet
// and the picture options of every run command (drawn by render/, see docs/rendering.md):
//   --frames DIR (PNGs)   --movie FILE.mp4 (through ffmpeg)   --fps N   --png FILE (the end)
//   frames evenly spaced in t~: --frame-dt DT | --frame-count N (or --frame-every K steps)
//   --layout NAME   --size WxH (default 1280x720)   --units tilde|physical
// Bad input throws UsageError (exit 2) or a CLI11 parse error (exit 2) naming the option and
// what is allowed.
#include <CLI/CLI.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/pictures/render_options.hpp"
#include "solver/core/params.hpp"

namespace adl::app {

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RunOptions {
  Params params;
  RenderOptions render;
  std::vector<std::string> sets;        // --set NAME=VALUE, in order
  std::vector<std::string> time_specs;  // as given; see times()
  std::string out_dir;
  bool quiet = false;                   // --quiet: no progress on stderr
  double warn_wall = 600;               // --warn-wall S: say so when a run will take longer
  // Output times in t~ (ascending), converted with the run's units.
  std::vector<double> times() const;
};

// Which option groups a command takes.
// kPictures: --frames --png --movie --fps --frame-dt --frame-count --frame-every and the
// kFrame ones (--layout --size --units); kProgress: --quiet --warn-wall.
enum RunOptionParts : unsigned { kParams = 1, kTimes = 2, kOut = 4, kPictures = 8, kProgress = 16,
                                 kFrame = 32,
                                 kRunParts = kParams | kTimes | kOut | kPictures | kProgress };
// Adds the shared options (the parts asked for) to `app`, bound to `o`.
void add_run_options(CLI::App& app, RunOptions& o, unsigned parts = kRunParts);
// After parsing: applies --set in order (UsageError "--set: ..."), validates the times with the
// final parameters and the picture options.
void finish_run_options(RunOptions& o);
// --set NAME=VALUE... alone (commands with their own options); apply_sets assigns them.
CLI::Option* add_set_option(CLI::App& app, std::vector<std::string>& sets);
void apply_sets(const std::vector<std::string>& sets, Params& params);

// Validators on the option's text (CLI11 runs them before converting): strict decimals
// (no hex, inf, nan, trailing text) in [lo, hi], and whole numbers in [lo, hi].
CLI::Validator number_in(double lo, double hi);
CLI::Validator whole_in(long lo, long hi);
// One of `names` (a choice): "'X' is not allowed; allowed are a, b, c"; shown as {a,b,c}.
CLI::Validator one_of(std::vector<std::string> names);
// A comma-separated list whose every item is a strict decimal >= lo (e.g. 0.1,1,10).
CLI::Validator number_list(double lo, bool whole = false);
std::vector<double> split_numbers(const std::string& list);

// "5" (t~) or "5.65e4yr" -> t~; NaN, infinite, negative or out-of-range values throw
// UsageError "<what>: '<spec>' is not a time; allowed are ...".
double parse_time(const std::string& spec, const TildeUnits& u, const std::string& what = "--times");
// "1280x720" -> width, height (16..8192 each); throws UsageError naming --size.
void parse_size(const std::string& spec, int& width, int& height);
// Creates DIR (and parents) and checks it is writable.
void prepare_out_dir(const std::string& dir);

}  // namespace adl::app
