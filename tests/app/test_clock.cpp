// One clock (issue 15, item 2): physical time is the integral of dt over the steps, whatever
// t_AD was in force at each. A scene lowers ion_c mid-run (t_AD halves); every place that
// shows or writes a time (Run::time_yr, Lua's time_yr(), write_profile's CSV header t_yr,
// the frame title, the HUD, a snapshot's /clock t_yr, a restart from it) must give the SPH's
// own elapsed time (its code-unit clock t_code x [t], which no parameter changes), and so
// one monotone physical time across the change.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "app/session/lua_session.hpp"
#include "app/session/run.hpp"
#include "app/session/run_pictures.hpp"
#include "solver/core/units.hpp"
#include "solver/io/hdf5_file.hpp"
#include "tests/run_binary.hpp"

namespace {
namespace fs = std::filesystem;
using namespace adl;

constexpr double kSameProduct = 1e-12;  // relative: t~ x unit against t_code x [t]
constexpr double kCsvDigits = 1e-9;     // relative: the CSV's 10 significant digits
constexpr double kShownDigits = 5e-4;   // relative: frames show 4 significant digits

// The SPH's elapsed physical time in years: its code-unit time (the integral of its steps'
// dt, in units that do not depend on ion_c) times the code unit [t].
double sph_elapsed_yr(const app::Run& run) {
  return run.solver().snapshot().real("t_code", 0, 1e300) * CodeUnits::paper().time / si::yr;
}

// "... (2.698e+04 yr) ..." -> 26980
double years_in(const std::string& text) {
  const size_t end = text.find(" yr)");
  const size_t open = text.rfind('(', end);
  EXPECT_NE(end, std::string::npos) << text;
  if (end == std::string::npos || open == std::string::npos) return -1;
  return std::stod(text.substr(open + 1, end - open - 1));
}

double hud_years(const render::FrameData& f) {
  for (const auto& line : f.hud)
    if (line.key == "t̃") return years_in(line.value);
  ADD_FAILURE() << "no time line in the HUD";
  return -1;
}

double csv_header_years(const fs::path& csv) {
  std::ifstream f(csv);
  std::string header;
  std::getline(f, header);  // "# t_tilde=... t_yr=..."
  const size_t at = header.find("t_yr=");
  EXPECT_NE(at, std::string::npos) << header;
  return at == std::string::npos ? -1 : std::stod(header.substr(at + 5));
}

double lua_time_yr(app::LuaSession& lua, const fs::path& file) {
  std::string error;
  const std::string code = "local f = io.open('" + file.string() +
                           "', 'w'); f:write(string.format('%.17g', time_yr())); f:close()";
  EXPECT_TRUE(lua.run_string(code, "=test", &error)) << error;
  std::ifstream f(file);
  double v = -1;
  f >> v;
  return v;
}

struct Sample {
  double t_tilde, elapsed_yr;
};

// Each place's time against the elapsed time.
void expect_one_clock(app::Run& run, app::LuaSession& lua, app::RunPictures& pictures, const fs::path& dir, int i) {
  const double yr = sph_elapsed_yr(run);
  EXPECT_NEAR(run.time_yr(), yr, kSameProduct * yr) << "Run::time_yr at sample " << i;
  EXPECT_NEAR(lua_time_yr(lua, dir / "yr.txt"), yr, kSameProduct * yr) << "time_yr() at " << i;
  const fs::path csv = dir / ("p" + std::to_string(i) + ".csv");
  std::string error;
  ASSERT_TRUE(lua.run_string("write_profile('" + csv.string() + "')", "=test", &error)) << error;
  EXPECT_NEAR(csv_header_years(csv), yr, kCsvDigits * yr) << "CSV t_yr at " << i;
  const render::FrameData f = pictures.build(run);
  EXPECT_NEAR(years_in(f.title), yr, kShownDigits * yr) << "frame title at " << i << ": " << f.title;
  EXPECT_NEAR(hud_years(f), yr, kShownDigits * yr) << "HUD at " << i;
}

TEST(Clock, MidRunIonCChangeKeepsOnePhysicalTimeEverywhereAndAcrossARestart) {
  const fs::path dir = adl::testing::unique_temp_dir("clock");
  fs::create_directories(dir);
  app::Run run;
  run.quiet = true;
  run.set("sph_particles", 200.0);
  run.use_solver("sph");
  app::LuaSession lua(run, dir.string());
  app::RunPictures pictures;
  const double ion_c = run.params().real("ion_c");
  std::vector<Sample> samples;
  const double times[] = {0.01, 0.02, 0.03, 0.04};
  for (int i = 0; i < 4; ++i) {
    if (i == 2) run.set("ion_c", 0.5 * ion_c);  // t_AD halves from here on
    run.advance_to(times[i]);
    expect_one_clock(run, lua, pictures, dir, i);
    samples.push_back({run.time(), run.time_yr()});
  }
  // The change made the physics faster, not the clock: the parameters' own t_AD is half the
  // clock's now, so a time made from them would jump back by half.
  EXPECT_NEAR(run.params().tilde_units().time, 0.5 * run.clock_units().time, 1e-9 * run.clock_units().time);
  for (size_t k = 1; k < samples.size(); ++k) EXPECT_GT(samples[k].elapsed_yr, samples[k - 1].elapsed_yr) << k;

  // A snapshot after the change carries the clock; a restart continues it.
  const std::string snap = (dir / "s.h5").string();
  run.save_snapshot(snap);
  {
    io::H5Reader h5(snap);
    EXPECT_NEAR(h5.attribute_double("/clock", "t_yr"), run.time_yr(), kSameProduct * run.time_yr());
  }
  app::Run restarted;
  restarted.quiet = true;
  restarted.restart_from(snap);
  EXPECT_NEAR(restarted.time_yr(), run.time_yr(), kSameProduct * run.time_yr());
  EXPECT_EQ(restarted.params().real("ion_c"), 0.5 * ion_c);  // the changed physics goes on
  run.advance_to(0.05);
  restarted.advance_to(0.05);
  app::LuaSession restarted_lua(restarted, dir.string());
  app::RunPictures restarted_pictures;
  expect_one_clock(restarted, restarted_lua, restarted_pictures, dir, 5);
  EXPECT_NEAR(restarted.time_yr(), run.time_yr(), kSameProduct * run.time_yr());
  EXPECT_GT(restarted.time_yr(), samples.back().elapsed_yr);
  fs::remove_all(dir);
}

}  // namespace
