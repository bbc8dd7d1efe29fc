// Time arguments (issue 20, item 4): NaN, infinite, negative and beyond-reach times are
// refused with a message naming the argument, on the command line (exit 2 for a usage error,
// 1 for a run the step budget refuses), in scenes (adlayer run exits 1) and in the console
// (which goes on); a restored snapshot's time is checked too. Every command runs under
// `timeout`, so a regression that hangs fails the test instead of blocking the suite.
#include <gtest/gtest.h>

#include <H5Cpp.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "tests/run_binary.hpp"

namespace fs = std::filesystem;

namespace {
using Result = adl::testing::CommandResult;
constexpr const char* kTimeout = "timeout 120 ";  // exit 124 when it would hang

Result run(const std::string& args, const std::string& stdin_text = "") {
  const fs::path input = fs::temp_directory_path() / ("adlayer_stdin_" + adl::testing::test_tag());
  std::ofstream(input) << stdin_text;
  return adl::testing::run_command(std::string(kTimeout) + ADL_BINARY + " " + args + " < " +
                                   input.string());
}

fs::path scene(const std::string& code) {
  const fs::path p = fs::temp_directory_path() / ("adlayer_times_" + adl::testing::test_tag() + ".lua");
  std::ofstream(p) << code;
  return p;
}

bool mentions(const Result& r, const std::string& text) {
  return r.output.find(text) != std::string::npos;
}
}  // namespace

// --- command line ------------------------------------------------------------------

struct CliCase {
  std::string args;
  int code;
  std::string must_mention;
};
class CliTimes : public ::testing::TestWithParam<CliCase> {};

TEST_P(CliTimes, RefusedUpFrontWithTheArgumentNamed) {
  const CliCase c = GetParam();
  const fs::path out = adl::testing::unique_temp_dir("cli_times");
  const Result r = run(c.args + " --out " + out.string());
  EXPECT_EQ(r.code, c.code) << r.output;
  EXPECT_TRUE(mentions(r, c.must_mention)) << r.output;
  // refused before the first output: no profile, no summary
  for (const char* f : {"fd_summary.csv", "grid_summary.csv", "sph_summary.csv", "fd_t0.csv"})
    EXPECT_FALSE(fs::exists(out / f)) << f;
}
INSTANTIATE_TEST_SUITE_P(
    Cases, CliTimes,
    ::testing::Values(
        CliCase{"fd --times nan", 2, "--times: 'nan' is not a time; allowed are numbers >= 0"},
        CliCase{"fd --times 0,inf", 2, "--times: 'inf' is not a time"},
        CliCase{"fd --times -1", 2, "--times: '-1' is not a time"},
        CliCase{"fd --times 1e400", 2, "--times: '1e400' is not a time"},
        CliCase{"grid --times nanyr", 2, "--times: 'nanyr' is not a time"},
        // beyond the step budget: the predicted count and the parameter to change
        CliCase{"fd --set fd_points=100 --times 0,1e300", 1,
                "fd: reaching t~ = 1e+300 needs at least 5e+301 steps (fd_dt_max = 0.02)"},
        CliCase{"fd --set fd_points=100 --set energy_equation=true --times 1e300", 1,
                "give a nearer time or a larger fd_dt_max"},
        CliCase{"grid --set grid_points=50 --times 1e300", 1,
                "grid: reaching t~ = 1e+300 needs at least 2e+302 steps (grid_dt_max = 0.005)"},
        CliCase{"sph --set sph_particles=100 --times 1e300", 1, "more than sph_max_steps"}),
    [](const ::testing::TestParamInfo<CliCase>& i) { return "case" + std::to_string(i.index); });

TEST(CliTimes, StabilityNamesItsOwnOption) {
  const Result r = run("stability --t nan");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(mentions(r, "--t: 'nan' is not a time")) << r.output;
}

// --- scenes: adlayer run exits 1 with the message -------------------------------------

struct LuaCase {
  std::string code;
  std::string must_mention;
};
class LuaTimes : public ::testing::TestWithParam<LuaCase> {};

TEST_P(LuaTimes, SceneStopsWithTheArgumentNamed) {
  const LuaCase c = GetParam();
  const fs::path s = scene("set('fd_points', 100)\nsolver('fd')\n" + c.code + "\n");
  const Result r = run("run " + s.string() + " --quiet");
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_TRUE(mentions(r, c.must_mention)) << r.output;
}
INSTANTIATE_TEST_SUITE_P(
    Cases, LuaTimes,
    ::testing::Values(
        LuaCase{"advance_to(0/0)", "advance_to: t = "},
        LuaCase{"advance_to(0/0)", "is not allowed; allowed are finite times >= 0 in t~"},
        LuaCase{"advance_to(math.huge)", "advance_to: t = inf is not allowed"},
        LuaCase{"advance_to(-1)", "advance_to: t = -1 is not allowed"},
        LuaCase{"advance_to('nanyr')", "advance_to: t: 'nanyr' is not a time"},
        LuaCase{"advance(0/0)", "advance: dt = "},
        LuaCase{"advance(-0.5)", "advance: dt = -0.5 is not allowed"},
        LuaCase{"advance_until(function() return false end, 0/0, 0.1)", "advance_until: t_max = "},
        LuaCase{"advance_until(function() return false end, 1, 1e-300)",
                "advance_until: check_every = 1e-300 is not allowed; allowed are finite intervals of "
                "at least 1e-09 t~"},
        LuaCase{"advance_until(function() return false end, 1e5, 1e-3)",
                "advance_until: check_every: an interval of 0.001 t~ from t~ = 0 to 100000 makes 1e+08 calls"},
        LuaCase{"advance_to(1e300)", "fd: reaching t~ = 1e+300 needs at least"},
        LuaCase{"every(1e-300, function() end)",
                "every: interval = 1e-300 is not allowed; allowed are finite intervals of at least "
                "1e-09 t~"},
        LuaCase{"every(0/0, function() end)", "every: interval = "},
        LuaCase{"every(1e-3, function() end)\nadvance_to(1e5)",
                "every: interval: an interval of 0.001 t~ from t~ = 0 to 100000 makes 1e+08 calls, "
                "more than the 10000000 one advance allows"}),
    [](const ::testing::TestParamInfo<LuaCase>& i) { return "case" + std::to_string(i.index); });

TEST(LuaTimes, ConsoleReportsAndGoesOn) {
  const Result r = run("console",
                       "solver('fd')\nadvance_to(0/0)\nadvance(math.huge)\nevery(1e-300, function() end)\n"
                       "advance_to(1e300)\nadvance(0.5)\nprint('t=' .. time())\n");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(mentions(r, "advance_to: t = ")) << r.output;
  EXPECT_TRUE(mentions(r, "advance: dt = inf is not allowed")) << r.output;
  EXPECT_TRUE(mentions(r, "every: interval = 1e-300 is not allowed")) << r.output;
  EXPECT_TRUE(mentions(r, "needs at least")) << r.output;
  EXPECT_TRUE(mentions(r, "t=0.5")) << r.output;
}

TEST(LuaTimes, CallbacksAtAFineIntervalStillRunAll) {
  const fs::path s = scene("set('fd_points', 100)\nsolver('fd')\nn = 0\n"
                           "every(1e-3, function() n = n + 1 end)\nadvance_to(0.1)\nprint('calls=' .. n)\n");
  const Result r = run("run " + s.string() + " --quiet");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(mentions(r, "calls=100")) << r.output;
}

// --- a restored snapshot's time ------------------------------------------------------

TEST(SnapshotTime, NonFiniteTimeIsRefusedOnRestore) {
  const fs::path out = adl::testing::unique_temp_dir("snap_time");
  const fs::path a = scene("set('fd_points', 100)\nsolver('fd')\nadvance_to(0.5)\nsnapshot('s.h5')\n");
  ASSERT_EQ(run("run " + a.string() + " --out " + out.string()).code, 0);
  {
    H5::H5File f((out / "s.h5").string(), H5F_ACC_RDWR);
    H5::Attribute t = f.openGroup("/state").openAttribute("t_tilde");
    const double bad = NAN;
    t.write(H5::PredType::NATIVE_DOUBLE, &bad);
  }
  const fs::path b = scene("restore('s.h5')\nadvance_to(1)\n");
  const Result r = run("run " + b.string() + " --out " + out.string());
  EXPECT_EQ(r.code, 1) << r.output;
  // refused by the restore's own checks (the field named) before Run's check of the time
  EXPECT_TRUE(mentions(r, "'t_tilde' is not finite")) << r.output;
}
