#pragma once
// Shared command-line handling of the run commands (fd, sph, grid):
//   --set NAME=VALUE (repeatable; validated by the parameter table)
//   --times T1,T2,... (t~; a "yr" suffix means years, e.g. 5.65e4yr)
//   --out DIR
// and the picture options of every run command (drawn by render/, see docs/rendering.md):
//   --frames DIR (a PNG per output time, or every K steps with --frame-every K)
//   --png FILE (the last frame)   --movie FILE.mp4 (through ffmpeg)   --fps N
//   --layout NAME   --size WxH (default 1280x720)   --units tilde|physical
// Bad input throws UsageError with a message naming the option and what is allowed.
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
  std::vector<std::string> time_specs;  // as given; see times()
  std::string out_dir;
  std::vector<std::string> extra;       // options a command handles itself
  // Output times in t~ (ascending), converted with the run's units.
  std::vector<double> times() const;
};

// Parses the common options; options listed in `own` (with a value) go to `extra`
// as "--name", "value" pairs; anything else is an error.
RunOptions parse_run_options(const std::vector<std::string>& args,
                             const std::vector<std::string>& own = {});
// "5" (t~) or "5.65e4yr" -> t~; NaN, infinite, negative or out-of-range values throw
// UsageError "<what>: '<spec>' is not a time; allowed are ...".
double parse_time(const std::string& spec, const TildeUnits& u, const std::string& what = "--times");
// The value after the option args[i] (i is advanced to it); throws UsageError "<option> needs
// a value" at the end of the arguments. Every command's option loop uses it.
std::string option_value(const std::vector<std::string>& args, size_t& i);
// "1280x720" -> width, height (16..8192 each); throws UsageError naming --size.
void parse_size(const std::string& spec, int& width, int& height);
// Creates DIR (and parents) and checks it is writable.
void prepare_out_dir(const std::string& dir);

}  // namespace adl::app
