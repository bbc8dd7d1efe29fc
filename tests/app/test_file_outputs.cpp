// Outputs of the adlayer binary under failure: a write that fails (RLIMIT_FSIZE, SIGXFSZ
// ignored) exits non-zero naming the file and leaves the previous outputs and no
// temporary; the console reports it and goes on; kill -9 at ~20 random moments of
// `adlayer fd` and of a snapshot-writing scene never leaves an .h5 that h5dump cannot open,
// every snapshot left restores, and the next run removes the dead runs' temporaries.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <random>
#include <thread>

#include "tests/run_binary.hpp"
#include "tests/files.hpp"

namespace fs = std::filesystem;
using adl::testing::run_adlayer;
using adl::testing::run_command;

extern char** environ;

using adl::testing::read_file;
using adl::testing::temporaries_in;

namespace {
// adlayer ARGS under a file-size limit of `bytes` (sh's ulimit -f counts 512-byte blocks)
adl::testing::CommandResult limited(size_t blocks, const std::string& args, const std::string& input = "") {
  const fs::path in = fs::temp_directory_path() / ("adlayer_stdin_" + adl::testing::test_tag());
  std::ofstream(in) << input;
  return run_command("sh -c \"trap '' XFSZ; ulimit -f " + std::to_string(blocks) + "; exec " +
                     ADL_BINARY + " " + args + "\" < " + in.string());
}

// Starts adlayer ARGS in `dir` (output discarded); returns its pid.
pid_t start(const std::vector<std::string>& args, const fs::path& dir) {
  std::vector<std::string> a = {ADL_BINARY};
  a.insert(a.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& s : a) argv.push_back(s.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addchdir_np(&fa, dir.c_str());
  pid_t pid = -1;
  EXPECT_EQ(posix_spawn(&pid, ADL_BINARY, &fa, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&fa);
  return pid;
}

double seconds_to_finish(const std::vector<std::string>& args, const fs::path& dir) {
  const auto t0 = std::chrono::steady_clock::now();
  int status = 0;
  waitpid(start(args, dir), &status, 0);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Kills adlayer ARGS with SIGKILL at `n` random moments of its run; after each, `check`.
void kill_at_random_moments(const std::vector<std::string>& args, const fs::path& dir, int n,
                            const std::function<void()>& check) {
  const double full = seconds_to_finish(args, dir);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> when(0.0, 1.1 * full);
  for (int k = 0; k < n; ++k) {
    const pid_t pid = start(args, dir);
    std::this_thread::sleep_for(std::chrono::duration<double>(when(rng)));
    kill(pid, SIGKILL);
    waitpid(pid, nullptr, 0);
    check();
  }
}

bool h5dump_opens(const fs::path& f) {
  return run_command("h5dump -H " + f.string() + " > /dev/null").code == 0;
}
}  // namespace

TEST(FileOutputs, FailedWriteExitsNonZeroNamingTheFileAndKeepsTheOldOne) {
  const fs::path d = adl::testing::unique_temp_dir("fsize_fd");
  const std::string args = "fd --set fd_points=400 --times 0,1 --out " + d.string();
  ASSERT_EQ(run_adlayer(args).code, 0);
  const std::string old_h5 = read_file(d / "fd.h5"), old_csv = read_file(d / "fd_t1.csv");
  // the CSVs fit, fd.h5 does not
  const size_t blocks = (std::max(fs::file_size(d / "fd_t1.csv"), fs::file_size(d / "fd_summary.csv")) + 511) / 512 + 1;
  ASSERT_LT(blocks * 512, fs::file_size(d / "fd.h5"));
  const auto r = limited(blocks, args + " --set alpha0=2");
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("cannot write '" + (d / "fd.h5").string() + "'"), std::string::npos) << r.output;
  EXPECT_EQ(read_file(d / "fd.h5"), old_h5);
  EXPECT_NE(read_file(d / "fd_t1.csv"), old_csv);  // rewritten completely (alpha0 = 2)
  EXPECT_EQ(temporaries_in(d), 0);
  // a CSV too large: the old one stays, nothing else is left behind
  const auto small = limited(1, args);
  EXPECT_EQ(small.code, 1) << small.output;
  EXPECT_NE(small.output.find("fd_t0.csv"), std::string::npos) << small.output;
  EXPECT_EQ(temporaries_in(d), 0);
  EXPECT_EQ(read_file(d / "fd.h5"), old_h5);
}

TEST(FileOutputs, ConsoleReportsAFailedSnapshotAndGoesOn) {
  const fs::path d = adl::testing::unique_temp_dir("fsize_console");
  fs::create_directories(d);
  const std::string snap = (d / "s.h5").string();
  const auto r = limited(8, "console --out " + d.string(),
                         "set('fd_points', 300)\nsolver('fd')\nsnapshot('" + snap + "')\nadvance(0.2)\nprint('t=' .. time())\n");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("cannot write '" + snap + "'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("t=0.2"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(snap));
  EXPECT_EQ(temporaries_in(d), 0);
}

TEST(FileOutputs, KillNineNeverLeavesACorruptFile) {
  if (run_command("command -v h5dump").code != 0) GTEST_SKIP() << "needs h5dump (hdf5-tools)";
  const fs::path d = adl::testing::unique_temp_dir("kill_fd");
  fs::create_directories(d);
  int seen = 0;
  kill_at_random_moments({"fd", "--set", "fd_points=4000", "--times", "0,0.5,1,1.5,2", "--out", "."}, d, 20, [&] {
    for (const auto& e : fs::directory_iterator(d))
      if (e.path().extension() == ".h5") {
        ++seen;
        EXPECT_TRUE(h5dump_opens(e.path())) << e.path();
      }
  });
  EXPECT_GT(seen, 0);
  // a snapshot-writing scene killed: every s.h5 left restores
  std::ofstream(d / "write.lua") << "set('fd_points', 2000)\nsolver('fd')\nfor k = 1, 30 do\n"
                                    "  advance_to(k * 0.02)\n  snapshot('s.h5')\nend\n";
  std::ofstream(d / "read.lua") << "restore('s.h5')\nadvance(0.01)\n";
  int restored = 0;
  kill_at_random_moments({"run", "write.lua", "--out", "."}, d, 20, [&] {
    if (!fs::exists(d / "s.h5")) return;
    EXPECT_TRUE(h5dump_opens(d / "s.h5"));
    const auto r = run_command("cd " + d.string() + " && " + ADL_BINARY + " run read.lua --out .");
    EXPECT_EQ(r.code, 0) << r.output;
    ++restored;
  });
  EXPECT_GT(restored, 10);
  // the next complete run removes the dead runs' temporaries
  ASSERT_EQ(run_adlayer("fd --set fd_points=300 --times 0 --out " + d.string()).code, 0);
  EXPECT_EQ(temporaries_in(d), 0);
}
