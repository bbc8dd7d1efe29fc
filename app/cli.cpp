#include "app/cli.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace adl::app {

double parse_time(const std::string& spec, const TildeUnits& u) {
  std::string s = spec;
  double scale = 1.0;  // t~ by default
  if (s.size() > 2 && s.compare(s.size() - 2, 2, "yr") == 0) {
    s.resize(s.size() - 2);
    scale = si::yr / u.time;
  }
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size() || errno == ERANGE || !std::isfinite(v) || v < 0)
    throw UsageError("--times: '" + spec +
                     "' is not a time; allowed are numbers >= 0 in t~ or with a 'yr' suffix "
                     "(e.g. 0,3,5 or 5.65e4yr)");
  return v * scale;
}

std::vector<double> RunOptions::times() const {
  const TildeUnits u = params.tilde_units();
  std::vector<double> t;
  for (const auto& s : time_specs) t.push_back(parse_time(s, u));
  std::sort(t.begin(), t.end());
  t.erase(std::unique(t.begin(), t.end()), t.end());
  return t;
}

RunOptions parse_run_options(const std::vector<std::string>& args,
                             const std::vector<std::string>& own) {
  RunOptions o;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&](const std::string& opt) -> std::string {
      if (i + 1 >= args.size()) throw UsageError(opt + " needs a value");
      return args[++i];
    };
    if (a == "--set") {
      try {
        o.params.assign(value(a));
      } catch (const ParamError& e) {
        throw UsageError(std::string("--set: ") + e.what());
      }
    } else if (a == "--times") {
      std::stringstream ss(value(a));
      std::string item;
      while (std::getline(ss, item, ','))
        if (!item.empty()) o.time_specs.push_back(item);
    } else if (a == "--out") {
      o.out_dir = value(a);
    } else if (std::find(own.begin(), own.end(), a) != own.end()) {
      o.extra.push_back(a);
      o.extra.push_back(value(a));
    } else {
      throw UsageError("unknown option '" + a + "'");
    }
  }
  o.times();  // validates the time specs now, with the final parameters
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
