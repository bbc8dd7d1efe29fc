#include "app/cli.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "render/frame.hpp"

namespace adl::app {

double parse_time(const std::string& spec, const TildeUnits& u, const std::string& what) {
  std::string s = spec;
  double scale = 1.0;  // t~ by default
  if (s.size() > 2 && s.compare(s.size() - 2, 2, "yr") == 0) {
    s.resize(s.size() - 2);
    scale = si::yr / u.time;
  }
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size() || errno == ERANGE || !std::isfinite(v) || v < 0 ||
      !std::isfinite(v * scale))
    throw UsageError(what + ": '" + spec +
                     "' is not a time; allowed are numbers >= 0 in t~ or with a 'yr' suffix "
                     "(e.g. 0,3,5 or 5.65e4yr)");
  return v * scale;
}

void parse_size(const std::string& spec, int& width, int& height) {
  int w = 0, h = 0;
  char x = 0, extra = 0;
  if (std::sscanf(spec.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || (x != 'x' && x != 'X') ||
      w < 16 || h < 16 || w > 8192 || h > 8192)
    throw UsageError("--size: '" + spec + "' is not a frame size; allowed is WxH with W and H "
                     "in 16..8192 pixels (e.g. 1280x720)");
  width = w, height = h;
}

namespace {
long parse_count(const std::string& opt, const std::string& text, long lo, long hi) {
  errno = 0;
  char* end = nullptr;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno == ERANGE || v < lo || v > hi)
    throw UsageError(opt + ": '" + text + "' is not allowed; give a whole number in " +
                     std::to_string(lo) + ".." + std::to_string(hi));
  return v;
}

// Picture options shared by the run commands; returns false when a is not one of them.
bool parse_render_option(const std::string& a, const std::function<std::string()>& value,
                         RenderOptions& r) {
  if (a == "--frames") r.frames_dir = value();
  else if (a == "--png") r.png_path = value();
  else if (a == "--movie") r.movie_path = value();
  else if (a == "--layout") r.layout = value();
  else if (a == "--size") parse_size(value(), r.width, r.height);
  else if (a == "--fps") r.fps = int(parse_count(a, value(), 1, 240));
  else if (a == "--frame-every") r.frame_every = parse_count(a, value(), 1, 1000000000);
  else if (a == "--units") {
    const std::string u = value();
    if (u != "tilde" && u != "physical")
      throw UsageError("--units: '" + u + "' is not allowed; allowed are tilde, physical");
    r.physical_units = u == "physical";
  } else {
    return false;
  }
  return true;
}

void check_render_options(const RenderOptions& r) {
  try {
    render::parse_layout(r.layout);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--layout: ") + e.what());
  }
  if (!r.movie_path.empty() && std::filesystem::path(r.movie_path).extension() != ".mp4")
    throw UsageError("--movie: '" + r.movie_path + "' must end in .mp4");
}
}  // namespace

std::vector<double> RunOptions::times() const {
  const TildeUnits u = params.tilde_units();
  std::vector<double> t;
  for (const auto& s : time_specs) t.push_back(parse_time(s, u));
  std::sort(t.begin(), t.end());
  t.erase(std::unique(t.begin(), t.end()), t.end());
  return t;
}

std::string option_value(const std::vector<std::string>& args, size_t& i) {
  if (i + 1 >= args.size()) throw UsageError(args[i] + " needs a value");
  return args[++i];
}

RunOptions parse_run_options(const std::vector<std::string>& args,
                             const std::vector<std::string>& own) {
  RunOptions o;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&] { return option_value(args, i); };
    if (a == "--set") {
      try {
        o.params.assign(value());
      } catch (const ParamError& e) {
        throw UsageError(std::string("--set: ") + e.what());
      }
    } else if (a == "--times") {
      std::stringstream ss(value());
      std::string item;
      while (std::getline(ss, item, ','))
        if (!item.empty()) o.time_specs.push_back(item);
    } else if (a == "--out") {
      o.out_dir = value();
    } else if (parse_render_option(a, value, o.render)) {
      // handled
    } else if (std::find(own.begin(), own.end(), a) != own.end()) {
      o.extra.push_back(a);
      o.extra.push_back(value());
    } else {
      throw UsageError("unknown option '" + a + "'");
    }
  }
  o.times();  // validates the time specs now, with the final parameters
  check_render_options(o.render);
  return o;
}

void prepare_out_dir(const std::string& dir) {
  if (dir.empty()) throw UsageError("--out DIR is required");
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    throw UsageError("--out: cannot create folder '" + dir + "': " + ec.message());
  const std::string probe = dir + "/.adlayer_write_test";
  std::ofstream f(probe);
  if (!f) throw UsageError("--out: folder '" + dir + "' is not writable");
  f.close();
  std::filesystem::remove(probe, ec);
}

}  // namespace adl::app
