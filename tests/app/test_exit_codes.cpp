// Exit codes (issue 20, items 6 and 8): 1 for a failed run or output (a --movie that cannot
// be written like a --png that cannot, a stability matrix whose every run was refused, a
// scene error), 2 for a usage error; frame_size names the size it refuses; and the SPH
// results do not depend on sph_threads, also when it changes at a restart.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/run_binary.hpp"
#include "tests/files.hpp"

namespace fs = std::filesystem;

using adl::testing::read_file;

namespace {
using Result = adl::testing::CommandResult;
Result run(const std::string& args) {
  return adl::testing::run_command("timeout 300 " + std::string(ADL_BINARY) + " " + args +
                                   " < /dev/null");
}
fs::path scene(const std::string& name, const std::string& code) {
  const fs::path p = fs::temp_directory_path() / ("adlayer_exit_" + name + "_" + adl::testing::test_tag() + ".lua");
  std::ofstream(p) << code;
  return p;
}
bool mentions(const Result& r, const std::string& text) {
  return r.output.find(text) != std::string::npos;
}
}  // namespace

TEST(ExitCodes, FailedMovieExitsOneLikeAFailedPng) {
  const fs::path out = adl::testing::unique_temp_dir("movie_fail");
  const std::string common = "fd --set fd_points=100 --times 0.1,0.2 --size 64x48 --out " + out.string();
  const Result movie = run(common + " --movie /proc/adlayer_no_such_dir/m.mp4");
  EXPECT_EQ(movie.code, 1) << movie.output;
  EXPECT_TRUE(mentions(movie, "--movie: /proc/adlayer_no_such_dir/m.mp4 was not written")) << movie.output;
  EXPECT_TRUE(fs::exists(out / "fd_summary.csv")) << movie.output;  // the run's tables are kept
  const Result png = run(common + " --png /proc/adlayer_no_such_dir/f.png");
  EXPECT_EQ(png.code, 1) << png.output;
}

TEST(ExitCodes, AWrittenMovieExitsZero) {
  const fs::path out = adl::testing::unique_temp_dir("movie_ok");
  const Result r = run("fd --set fd_points=100 --times 0.1,0.2 --size 64x48 --out " + out.string() +
                       " --movie " + (out / "m.mp4").string());
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(fs::exists(out / "m.mp4")) << r.output;
}

TEST(ExitCodes, StabilityWithEveryRunRefusedExitsOne) {
  // alpha0 = 1000 is outside its range: every run of the matrix is refused up front
  const Result r = run("stability --quick --N 250 --alpha0 1000,2000 --eps 1 --C 1");
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_TRUE(mentions(r, "every run (2 of 2) was refused up front; nothing was run")) << r.output;
}

TEST(ExitCodes, BadSetIsAUsageErrorInEveryCommand) {
  for (const char* cmd : {"fd --times 1 --out /tmp", "stability --quick", "bench"}) {
    const Result r = run(std::string(cmd) + " --set no_such_parameter=1");
    EXPECT_EQ(r.code, 2) << cmd << "\n" << r.output;
    EXPECT_TRUE(mentions(r, "--set: ")) << cmd << "\n" << r.output;
  }
}

TEST(ExitCodes, FrameSizeNamesTheSizeItRefuses) {
  for (const char* bad : {"frame_size(2^40, 720)", "frame_size(1280.5, 720)", "frame_size(1280, -720)"}) {
    const fs::path s = scene("size", std::string(bad) + "\n");
    const Result r = run("run " + s.string());
    EXPECT_EQ(r.code, 1) << bad << "\n" << r.output;
    EXPECT_TRUE(mentions(r, "whole numbers of pixels in [16, 8192]")) << bad << "\n" << r.output;
    EXPECT_FALSE(mentions(r, "0x0")) << bad << "\n" << r.output;
  }
  const fs::path s = scene("size40", "frame_size(2^40, 720)\n");
  EXPECT_TRUE(mentions(run("run " + s.string()), "1099511627776 x 720")) ;
}

// The kept implicit-drift Jacobian stays when sph_threads changes (mid-run or after a
// restart), so the profile is bit-identical to the run that never changed it.
TEST(ThreadsAcrossRestart, SphResultsAreBitIdentical) {
  const fs::path out = adl::testing::unique_temp_dir("threads_restart");
  fs::create_directories(out);
  const fs::path a = scene("a", "set('sph_particles', 300)\nsolver('sph')\nadvance_to(0.1)\n"
                                "snapshot('s.h5')\nadvance_to(0.2)\nwrite_profile('direct.csv')\n");
  const fs::path b = scene("b", "restore('s.h5')\nset('sph_threads', 2)\nadvance_to(0.2)\n"
                                "write_profile('restarted.csv')\n");
  const fs::path c = scene("c", "set('sph_particles', 300)\nsolver('sph')\nadvance_to(0.1)\n"
                                "set('sph_threads', 3)\nadvance_to(0.2)\nwrite_profile('midrun.csv')\n");
  ASSERT_EQ(run("run " + a.string() + " --quiet --out " + out.string()).code, 0);
  const Result rb = run("run " + b.string() + " --quiet --out " + out.string());
  ASSERT_EQ(rb.code, 0) << rb.output;
  const Result rc = run("run " + c.string() + " --quiet --out " + out.string());
  ASSERT_EQ(rc.code, 0) << rc.output;
  // and the thread count given on the command line at a restart
  const fs::path d = scene("d", "solver('sph')\nadvance_to(0.2)\nwrite_profile('cli.csv')\n");
  const Result rd = run("run " + d.string() + " --quiet --set sph_threads=2 --restart " +
                        (out / "s.h5").string() + " --out " + out.string());
  ASSERT_EQ(rd.code, 0) << rd.output;
  const std::string direct = read_file(out / "direct.csv");
  ASSERT_FALSE(direct.empty());
  for (const char* f : {"restarted.csv", "midrun.csv", "cli.csv"})  // byte for byte
    EXPECT_TRUE(read_file(out / f) == direct) << f << " differs from direct.csv";
}
