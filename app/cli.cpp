#include "app/cli.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/pictures/frame_schedule.hpp"
#include "render/frame.hpp"

namespace adl::app {

double parse_time(const std::string& spec, const TildeUnits& u, const std::string& what) {
  std::string s = spec;
  double scale = 1.0;  // t~ by default
  if (s.size() > 2 && s.compare(s.size() - 2, 2, "yr") == 0) {
    s.resize(s.size() - 2);
    scale = si::yr / u.time;
  }
  double v = 0;
  if (!parse_decimal(s, v) || !std::isfinite(v) || v < 0 || !std::isfinite(v * scale))
    throw UsageError(what + ": '" + spec +
                     "' is not a time; allowed are numbers >= 0 in t~ or with a 'yr' suffix "
                     "(e.g. 0,3,5 or 5.65e4yr)");
  return v * scale;
}

void parse_size(const std::string& spec, int& width, int& height) {
  const size_t x = spec.find_first_of("xX");
  double w = 0, h = 0;
  if (x == std::string::npos || !parse_decimal(spec.substr(0, x), w) ||
      !parse_decimal(spec.substr(x + 1), h) || w != std::floor(w) || h != std::floor(h) ||
      w < 16 || h < 16 || w > 8192 || h > 8192)
    throw UsageError("--size: '" + spec + "' is not a frame size; allowed is WxH with W and H "
                     "in 16..8192 pixels (e.g. 1280x720)");
  width = int(w), height = int(h);
}

namespace {
std::string format_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

std::string check_number(const std::string& text, double lo, double hi, bool whole) {
  double v = 0;
  std::string allowed = whole ? "a whole number" : "a number";
  if (lo > -1e299 && hi < 1e299) allowed += " in " + format_number(lo) + ".." + format_number(hi);
  else if (lo > -1e299) allowed += " >= " + format_number(lo);
  if (!parse_decimal(text, v) || !std::isfinite(v))
    return "'" + text + "' is not a number; allowed is " + allowed;
  if (whole && v != std::floor(v)) return "'" + text + "' is not an integer; allowed is " + allowed;
  if (v < lo || v > hi) return "'" + text + "' is out of range; allowed is " + allowed;
  return "";
}

void check_render_options(RenderOptions& r, const TildeUnits& u) {
  if (!r.movie_path.empty() && std::filesystem::path(r.movie_path).extension() != ".mp4")
    throw UsageError("--movie: '" + r.movie_path + "' must end in .mp4");
  const int spacings = !r.frame_dt_spec.empty() + (r.frame_count > 0) + (r.frame_every > 0);
  if (spacings > 1)
    throw UsageError("--frame-dt, --frame-count and --frame-every: give at most one of them");
  if (!r.frame_dt_spec.empty()) {
    r.frame_dt = parse_time(r.frame_dt_spec, u, "--frame-dt");
    if (!(r.frame_dt > 0)) throw UsageError("--frame-dt: '" + r.frame_dt_spec + "' is not allowed; "
                                            "allowed are times > 0 in t~ or with a 'yr' suffix");
  }
}

void add_picture_options(CLI::App& app, RenderOptions& r) {
  const char* g = "Pictures (docs/rendering.md)";
  app.add_option("--frames", r.frames_dir, "write the frames, evenly spaced in t~ (see --frame-dt), "
                 "as PNGs into DIR")->type_name("DIR")->group(g);
  app.add_option("--png", r.png_path, "write the last frame as a PNG")->type_name("FILE")->group(g);
  app.add_option("--movie", r.movie_path, "write an H.264 movie of the frames through ffmpeg")
      ->type_name("FILE.mp4")->group(g);
  app.add_option("--fps", r.fps, "movie frames per second")->check(whole_in(1, 240))
      ->capture_default_str()->group(g);
  app.add_option("--frame-dt", r.frame_dt_spec, "a frame every DT of t~ (or years with a 'yr' "
                 "suffix) from the start to the last output time")->type_name("DT")->group(g);
  app.add_option("--frame-count", r.frame_count, "N frames evenly spaced from the start to the "
                 "last output time (default: 5 s of movie at --fps)")->type_name("N")
      ->check(whole_in(1, 100000))->group(g);
  app.add_option("--frame-every", r.frame_every, "a frame every K steps instead (sph only; not "
                 "evenly spaced in t~)")->type_name("K")->check(whole_in(1, 1000000000))->group(g);
  app.add_option("--follow", r.follow_ion, "follow ion ID (sph only): ringed and labelled on "
                 "every frame, its state changes printed, its history (z, B, v_d, h, state per "
                 "step) written to follow_ion_ID.csv (docs/ion-escape.md)")
      ->type_name("ID")->check(whole_in(0, 1000000000))->group(g);
}

void add_frame_options(CLI::App& app, RenderOptions& r) {
  const char* g = "Pictures (docs/rendering.md)";
  std::string layouts;
  for (const auto& l : render::layout_names()) layouts += (layouts.empty() ? "" : ", ") + l;
  app.add_option("--layout", r.layout, "frame layout; allowed: " + layouts)
      ->check(one_of(render::layout_names()))->capture_default_str()->group(g);
  app.add_option_function<std::string>("--size", [&r](const std::string& s) {
    parse_size(s, r.width, r.height);
  }, "frame size in pixels, WxH with W, H in 16..8192 (default 1280x720)")->type_name("WxH")
      ->group(g);
  app.add_option_function<std::string>("--units", [&r](const std::string& u) {
    r.physical_units = u == "physical";
  }, "axis units: tilde (Shu's units) or physical (AU, kg/m^3, nT, km/s) (default tilde)")
      ->check(one_of({"tilde", "physical"}))->type_name("U")->group(g);
}
}  // namespace

CLI::Validator number_in(double lo, double hi) {
  return CLI::Validator([lo, hi](std::string& s) { return check_number(s, lo, hi, false); },
                        "NUMBER in " + format_number(lo) + ".." + format_number(hi));
}

CLI::Validator whole_in(long lo, long hi) {
  return CLI::Validator([lo, hi](std::string& s) { return check_number(s, double(lo), double(hi), true); },
                        "INT in " + std::to_string(lo) + ".." + std::to_string(hi));
}

CLI::Validator one_of(std::vector<std::string> names) {
  std::string braces, words;
  for (const auto& n : names) {
    braces += (braces.empty() ? "" : ",") + n;
    words += (words.empty() ? "" : ", ") + n;
  }
  return CLI::Validator([names, words](std::string& s) -> std::string {
    if (std::find(names.begin(), names.end(), s) != names.end()) return "";
    return "'" + s + "' is not allowed; allowed are " + words;
  }, "{" + braces + "}");
}

std::vector<double> split_numbers(const std::string& list) {
  std::vector<double> out;
  std::stringstream ss(list);
  std::string item;
  while (std::getline(ss, item, ',')) {
    double v = 0;
    if (!item.empty() && parse_decimal(item, v)) out.push_back(v);
  }
  return out;
}

CLI::Validator number_list(double lo, bool whole) {
  return CLI::Validator([lo, whole](std::string& s) -> std::string {
    std::stringstream ss(s);
    std::string item;
    int count = 0;
    while (std::getline(ss, item, ',')) {
      const std::string e = check_number(item, lo, 1e300, whole);
      if (!e.empty()) return e;
      ++count;
    }
    return count ? "" : "give a comma-separated list, got '" + s + "'";
  }, std::string(whole ? "INT" : "NUMBER") + "S >= " + format_number(lo));
}

std::vector<double> RunOptions::times() const {
  const TildeUnits u = params.tilde_units();
  std::vector<double> t;
  for (const auto& s : time_specs) t.push_back(parse_time(s, u));
  std::sort(t.begin(), t.end());
  t.erase(std::unique(t.begin(), t.end()), t.end());
  return t;
}

CLI::Option* add_set_option(CLI::App& app, std::vector<std::string>& sets) {
  return app.add_option("--set", sets, "set a parameter, repeatable (`adlayer params` lists "
                        "names, units, defaults and ranges)")->type_name("NAME=VALUE")
      ->allow_extra_args(false);
}

void apply_sets(const std::vector<std::string>& sets, Params& params) {
  for (const auto& nv : sets) {
    try {
      params.assign(nv);
    } catch (const ParamError& e) {
      throw UsageError(std::string("--set: ") + e.what());
    }
  }
}

void add_run_options(CLI::App& app, RunOptions& o, unsigned parts) {
  if (parts & kParams) add_set_option(app, o.sets);
  if (parts & kTimes)
    app.add_option("--times", o.time_specs, "output times, comma-separated, in t~ (Shu's time "
                   "unit) or years with a 'yr' suffix, e.g. 0,3,5 or 5.65e4yr")
        ->type_name("T1,T2,...")->delimiter(',')->allow_extra_args(false);
  if (parts & kOut)
    app.add_option("--out", o.out_dir, "output folder (created)")->type_name("DIR");
  if (parts & kPictures) add_picture_options(app, o.render);
  if (parts & (kPictures | kFrame)) add_frame_options(app, o.render);
  if (parts & kProgress) {
    app.add_flag("--quiet", o.quiet, "no progress line on stderr (it is shown only on a terminal)");
    app.add_option("--warn-wall", o.warn_wall, "say so at the start when the run's predicted wall "
                   "time exceeds S seconds")->type_name("S")->check(number_in(0, 1e9))
        ->capture_default_str();
  }
}

void finish_run_options(RunOptions& o) {
  apply_sets(o.sets, o.params);
  std::vector<std::string> specs;
  for (const auto& s : o.time_specs)
    if (!s.empty()) specs.push_back(s);
  o.time_specs = specs;
  o.times();  // validates the time specs now, with the final parameters
  check_render_options(o.render, o.params.tilde_units());
  const std::vector<double> t = o.times();
  if (o.render.frame_dt > 0 && !t.empty() &&
      FrameSchedule::count_for(o.render.frame_dt, 0.0, t.back()) > FrameSchedule::kMaxFrames)
    throw UsageError("--frame-dt: '" + o.render.frame_dt_spec + "' makes more than " +
                     std::to_string(FrameSchedule::kMaxFrames) + " frames up to t~ = " +
                     format_number(t.back()) + "; give a larger interval or --frame-count N");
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
