// Progress on stderr (issue 16): fd, grid, sph and run show t~, steps, rate and ETA in place on
// a terminal (a pseudo-terminal from script(1)), nothing when stderr is not a terminal or with
// --quiet; a run predicted to exceed --warn-wall says so.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "tests/run_binary.hpp"

namespace fs = std::filesystem;

namespace {
using adl::testing::CommandResult;
using adl::testing::run_command;

bool has(const std::string& s, const std::string& text) { return s.find(text) != std::string::npos; }

std::string read_file(const fs::path& p) {
  std::ifstream f(p);
  return std::string(std::istreambuf_iterator<char>(f), {});
}

bool have_script() { return run_command("command -v script").code == 0; }

// adlayer ARGS in a pseudo-terminal; stdout goes to a file, so what script(1) prints is stderr.
CommandResult in_terminal(const std::string& args, const fs::path& stdout_file) {
  const std::string inner = std::string(ADL_BINARY) + " " + args + " > " + stdout_file.string();
  return run_command("script -qec \"" + inner + "\" /dev/null < /dev/null");
}

// About 1.5 s of fd steps (a fine grid and a small time step), so the line is drawn.
const std::string kSlowFd = "fd --set fd_points=4000 --set fd_dt_max=0.002 --times 2,4";
}  // namespace

TEST(Progress, OnATerminalShowsTimeStepsRateAndEtaInPlace) {
  if (!have_script()) GTEST_SKIP() << "script(1) is not installed";
  const fs::path out = adl::testing::unique_temp_dir("progress_tty");
  const CommandResult r = in_terminal(kSlowFd + " --out " + out.string(), out.string() + ".stdout");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(has(r.output, "\rfd: t~ = ")) << r.output;
  for (const char* k : {"steps ", "steps/s", "ETA ", "%"}) EXPECT_TRUE(has(r.output, k)) << k << r.output;
  EXPECT_FALSE(has(r.output, "\nfd: t~ = ")) << "progress lines must be redrawn in place";
  // stdout (the file) keeps its lines and has no progress in it
  const std::string text = read_file(out.string() + ".stdout");
  EXPECT_TRUE(has(text, "fd: t~ = 2 ")) << text;
  EXPECT_FALSE(has(text, "ETA")) << text;
}

TEST(Progress, QuietOnATerminalAndSilentWhenNotATerminal) {
  if (!have_script()) GTEST_SKIP() << "script(1) is not installed";
  const fs::path out = adl::testing::unique_temp_dir("progress_quiet");
  const CommandResult quiet = in_terminal(kSlowFd + " --quiet --out " + out.string(), out.string() + ".stdout");
  ASSERT_EQ(quiet.code, 0) << quiet.output;
  EXPECT_FALSE(has(quiet.output, "ETA")) << quiet.output;
  EXPECT_FALSE(has(quiet.output, "\r")) << quiet.output;
  const fs::path err = out.string() + ".stderr";
  const CommandResult piped = run_command("(" + std::string(ADL_BINARY) + " " + kSlowFd + " --out " +
                                          out.string() + " 2> " + err.string() + ")");
  ASSERT_EQ(piped.code, 0) << piped.output;
  EXPECT_EQ(read_file(err), "");
}

TEST(Progress, GridAndSphAndScenesToo) {
  if (!have_script()) GTEST_SKIP() << "script(1) is not installed";
  const fs::path out = adl::testing::unique_temp_dir("progress_solvers");
  const CommandResult grid = in_terminal("grid --set grid_points=3000 --times 1 --out " + out.string(),
                                         out.string() + ".grid");
  ASSERT_EQ(grid.code, 0) << grid.output;
  EXPECT_TRUE(has(grid.output, "\rgrid: t~ = ")) << grid.output;
  const CommandResult sph = in_terminal("sph --set sph_particles=4000 --times 0.3 --out " + out.string(),
                                        out.string() + ".sph");
  ASSERT_EQ(sph.code, 0) << sph.output;
  EXPECT_TRUE(has(sph.output, "\rsph: t~ = ")) << sph.output;
  fs::create_directories(out);
  const fs::path scene = out / "slow.lua";
  std::ofstream(scene) << "set('fd_points', 4000)\nset('fd_dt_max', 0.002)\nsolver('fd')\n"
                          "advance_to(4)\nprint('done')\n";
  const CommandResult lua = in_terminal("run " + scene.string(), out.string() + ".run");
  ASSERT_EQ(lua.code, 0) << lua.output;
  EXPECT_TRUE(has(lua.output, "steps/s")) << lua.output;
}

// stderr alone of adlayer ARGS (stdout discarded), not on a terminal.
std::string stderr_of(const std::string& args, const fs::path& file, int* code) {
  *code = run_command("(" + std::string(ADL_BINARY) + " " + args + " > /dev/null 2> " + file.string() + ")").code;
  return read_file(file);
}

TEST(Progress, ALongRunSaysSoAtTheStart) {
  const fs::path out = adl::testing::unique_temp_dir("progress_long");
  const fs::path err = out.string() + ".stderr";
  int code = -1;
  const std::string warned = stderr_of(kSlowFd + " --warn-wall 0.05 --out " + out.string(), err, &code);
  ASSERT_EQ(code, 0) << warned;
  EXPECT_TRUE(has(warned, "fd: this run will take about ")) << warned;
  EXPECT_EQ(warned.find("this run will take"), warned.rfind("this run will take")) << "said once";
  const std::string normal = stderr_of(kSlowFd + " --out " + out.string(), err, &code);
  EXPECT_EQ(normal, "");  // the default limit is 600 s
  const std::string quiet = stderr_of(kSlowFd + " --warn-wall 0.05 --quiet --out " + out.string(), err, &code);
  EXPECT_EQ(quiet, "");
}
