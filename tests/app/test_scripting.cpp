// Lua scenes and the console: parameters, callbacks, snapshots, errors.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "solver/io/csv.hpp"
#include "tests/run_binary.hpp"

namespace fs = std::filesystem;

namespace {
using Result = adl::testing::CommandResult;
Result run(const std::string& args, const std::string& stdin_text = "") {
  return adl::testing::run_adlayer(args, stdin_text);
}

fs::path scene(const std::string& name, const std::string& code) {
  const fs::path p = fs::temp_directory_path() / ("adlayer_scene_" + name + ".lua");
  std::ofstream(p) << code;
  return p;
}

fs::path fresh_dir(const std::string& name) { return adl::testing::unique_temp_dir(name); }
}  // namespace

TEST(Scripting, ShippedFig2SceneWritesItsProfiles) {
  const fs::path out = fresh_dir("fig2_scene");
  const Result r = run(std::string("run ") + ADL_SOURCE_DIR + "/scenes/fig2.lua --set fd_points=300 --out " +
                       out.string());
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* t : {"0", "3", "5", "10", "20"})
    EXPECT_TRUE(fs::exists(out / ("fd_t" + std::string(t) + ".csv"))) << t << "\n" << r.output;
}

TEST(Scripting, ScriptErrorExitsNonZeroNamingFileAndLine) {
  const fs::path s = scene("bad", "solver('fd')\nadvance(0.1)\nset('alpha0', -3)\n");
  const Result r = run("run " + s.string());
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find(s.filename().string() + ":3:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("[0, 100]"), std::string::npos) << r.output;
}

TEST(Scripting, CommandLineSetWinsOverTheScene) {
  const fs::path s = scene("lock", "set('alpha0', 2)\nprint('alpha0=' .. get('alpha0'))\n");
  const Result r = run("run " + s.string() + " --set alpha0=4");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("alpha0=4"), std::string::npos) << r.output;
}

TEST(Scripting, CallbacksFireAtEveryInterval) {
  const fs::path s = scene("every",
                           "set('fd_points', 200)\nsolver('fd')\nn = 0\n"
                           "every(0.25, function() n = n + 1 end)\nadvance_to(2)\n"
                           "print('calls=' .. n .. ' t=' .. time())\n");
  const Result r = run("run " + s.string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("calls=8 t=2"), std::string::npos) << r.output;
}

TEST(Scripting, MidRunChangeIsLoggedWithItsTime) {
  const fs::path s = scene("midrun",
                           "set('fd_points', 200)\nsolver('fd')\nadvance_to(1)\n"
                           "set('ion_c_prime', 0)\nadvance_to(2)\nfor _, l in ipairs(history()) do print(l) end\n");
  const Result r = run("run " + s.string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("t~=1: set ion_c_prime = 0"), std::string::npos) << r.output;
}

TEST(Scripting, SnapshotAndRestoreContinueExactly) {
  const fs::path out = fresh_dir("snap_scene");
  const fs::path s = scene("snap",
                           "set('fd_points', 300)\nsolver('fd')\nadvance_to(1)\nsnapshot('s.h5')\n"
                           "advance_to(2)\nwrite_profile('straight.csv')\n"
                           "restore('s.h5')\nassert(time() == 1)\nadvance_to(2)\n"
                           "write_profile('restored.csv')\n");
  const Result r = run("run " + s.string() + " --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.output;
  const auto a = adl::io::read_table_csv((out / "straight.csv").string());
  const auto b = adl::io::read_table_csv((out / "restored.csv").string());
  EXPECT_EQ(adl::io::column(a, "B_tilde"), adl::io::column(b, "B_tilde"));
}

TEST(Scripting, ConsoleKeepsRunningAfterErrors) {
  const Result r = run("console", "solver('fd')\nset('nonsense', 1)\nundefined_fn()\nadvance(0.5)\nprint('t=' .. time())\n");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("unknown parameter 'nonsense'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("t=0.5"), std::string::npos) << r.output;
}

TEST(Scripting, MissingSceneFileIsAClearError) {
  const Result r = run("run /nonexistent/scene.lua");
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.output.find("'/nonexistent/scene.lua' does not exist"), std::string::npos) << r.output;
}

TEST(Scripting, RestartFromTheCommandLineIsBitIdentical) {
  const fs::path a = fresh_dir("restart_a"), b = fresh_dir("restart_b");
  const fs::path s = scene("restart",
                           "set('fd_points', 300)\nset('alpha0', 2)\nsolver('fd')\nadvance_to(1)\n"
                           "snapshot('t1.h5')\nadvance_to(2.5)\nwrite_profile('end.csv')\n");
  const Result straight = run("run " + s.string() + " --out " + a.string());
  ASSERT_EQ(straight.code, 0) << straight.output;
  const Result resumed =
      run("run " + s.string() + " --out " + b.string() + " --restart " + (a / "t1.h5").string());
  ASSERT_EQ(resumed.code, 0) << resumed.output;
  const auto x = adl::io::read_table_csv((a / "end.csv").string());
  const auto y = adl::io::read_table_csv((b / "end.csv").string());
  EXPECT_EQ(adl::io::column(x, "B_tilde"), adl::io::column(y, "B_tilde"));
  EXPECT_EQ(adl::io::column(x, "z_tilde"), adl::io::column(y, "z_tilde"));
}

TEST(Scripting, RestartFromAForeignFileIsRefused) {
  const fs::path junk = fs::temp_directory_path() / "adlayer_junk.h5";
  std::ofstream(junk) << "garbage";
  const fs::path s = scene("junk", "solver('fd')\n");
  const Result r = run("run " + s.string() + " --restart " + junk.string());
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.output.find(junk.string()), std::string::npos) << r.output;
}

TEST(Cli, HelpForEveryCommand) {
  const Result all = run("--help");
  EXPECT_EQ(all.code, 0);
  for (const char* c : {"fd", "params", "run", "console"}) {
    EXPECT_NE(all.output.find(std::string("  ") + c + " "), std::string::npos) << c;
    const Result one = run(std::string(c) + " --help");
    EXPECT_EQ(one.code, 0) << c;
    EXPECT_NE(one.output.find(std::string("usage: adlayer ") + c), std::string::npos) << one.output;
  }
}

TEST(Scripting, FramesAndMoviesFromAScene) {
  const fs::path out = fresh_dir("frames_scene");
  const fs::path s = scene("frames",
                           "set('fd_points', 200)\nsolver('fd')\nframe('a.png')\n"
                           "movie_start('m.mp4', 5)\nevery(0.25, function() movie_frame() end)\n"
                           "advance_to(1)\nprint('movie frames=' .. movie_stop())\nframe('b.png', 'full')\n");
  const Result r = run("run " + s.string() + " --out " + out.string());
  const bool have_ffmpeg = std::system("command -v ffmpeg > /dev/null 2>&1") == 0;
  if (!have_ffmpeg) {
    EXPECT_NE(r.code, 0);
    EXPECT_NE(r.output.find("ffmpeg"), std::string::npos) << r.output;
    return;
  }
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("movie frames=4"), std::string::npos) << r.output;
  for (const char* f : {"a.png", "b.png", "m.mp4"}) EXPECT_GT(fs::file_size(out / f), 1000u) << f;
  // The state changed between the two frames: the PNGs differ.
  std::ifstream a(out / "a.png", std::ios::binary), b(out / "b.png", std::ios::binary);
  const std::string pa((std::istreambuf_iterator<char>(a)), {}), pb((std::istreambuf_iterator<char>(b)), {});
  EXPECT_NE(pa, pb);
}

TEST(Scripting, BadLayoutIsAClearError) {
  const fs::path s = scene("badlayout", "solver('fd')\nframe('x.png', 'nonsense')\n");
  const Result r = run("run " + s.string());
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.output.find("layout 'nonsense' is not known"), std::string::npos) << r.output;
}
