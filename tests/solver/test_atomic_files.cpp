// Atomic outputs: every write either succeeds completely or leaves the previous file as it
// was and no temporary, and throws a std::runtime_error naming the file. Failures are
// injected at many fill levels two ways: RLIMIT_FSIZE (write() fails with EFBIG past N
// bytes; SIGXFSZ ignored) and, where mounting is permitted (root), a real 64 KiB tmpfs
// filled to a level with a filler file (ENOSPC). Stale temporaries of dead processes go.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/mount.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>

#include "solver/fd/fd_solver.hpp"
#include "solver/io/atomic_file.hpp"
#include "solver/io/csv.hpp"
#include "solver/io/profile_h5.hpp"
#include "solver/io/snapshot_h5.hpp"
#include "tests/files.hpp"

using namespace adl;
namespace fs = std::filesystem;

using adl::testing::read_file;
using adl::testing::temporaries_in;

namespace {

// Writers under test: each writes `path` with content depending on `version`.
struct Writer {
  const char* name;
  std::function<void(const std::string& path, int version)> write;
};

std::vector<Writer> writers() {
  static Params p = [] {
    Params q;
    q.set("fd_points", 300.0);
    return q;
  }();
  static FdSolver solver(FdConfig::from(p));
  return {
      {"snapshot",
       [](const std::string& path, int v) {
         io::write_snapshot(path, {solver.snapshot(), p, "", "test", {{double(v), "version " + std::to_string(v)}}});
       }},
      {"profile csv",
       [](const std::string& path, int v) {
         Profile pr = solver.profile();
         pr.t_tilde = v;
         io::write_profile_csv(path, pr, p.tilde_units());
       }},
      {"profiles h5",
       [](const std::string& path, int v) {
         io::write_profiles_h5(path, "fd", {solver.profile()}, io::Table{{"t_tilde"}, {{double(v)}}}, p, "test");
       }},
  };
}

// For one writer and a way to fail after `level` bytes: the old file survives every failure.
void check_fill_levels(const Writer& w, const fs::path& d, const std::function<void(size_t)>& limit,
                       const std::function<void()>& unlimit, bool exact, int* failures,
                       int* successes) {
  const std::string path = (d / "out.dat").string();
  unlimit();
  fs::remove(path);
  w.write(path, 1);
  const std::string old_bytes = read_file(path);
  // size of the new version, written elsewhere without a limit
  const std::string probe = (d / "probe.dat").string();
  w.write(probe, 2);
  const size_t full = fs::file_size(probe);
  fs::remove(probe);
  for (int k = 0; k <= 24; ++k) {
    const size_t level = full * size_t(k) / 20;  // 0 %, 5 %, ... 120 % of what is needed
    limit(level);
    bool threw = false;
    std::string message;
    try {
      w.write(path, 2);
    } catch (const std::runtime_error& e) {
      threw = true;
      message = e.what();
    }
    unlimit();
    EXPECT_EQ(temporaries_in(d), 0) << w.name << " at " << level << " bytes";
    if (threw) {
      ++*failures;
      EXPECT_NE(message.find(path), std::string::npos) << message;
      EXPECT_EQ(read_file(path), old_bytes) << w.name << ": the old file changed after a failure at " << level;
      if (exact) {
        EXPECT_LT(level, full) << w.name << " failed with room for it: " << message;
      }
    } else {
      ++*successes;
      if (exact) {
        EXPECT_GE(level, full) << w.name << " claimed success with " << level << " of " << full << " bytes";
      }
      EXPECT_EQ(fs::file_size(path), full);
      w.write(path, 1);  // back to the old version for the next level
    }
  }
}
}  // namespace

TEST(AtomicFiles, FileSizeLimitAtManyLevels) {
  const fs::path d = fs::temp_directory_path() / "adlayer_test_atomic_fsize";
  fs::remove_all(d);
  fs::create_directories(d);
  struct sigaction ignore {}, previous {};
  ignore.sa_handler = SIG_IGN;
  sigaction(SIGXFSZ, &ignore, &previous);
  rlimit original{};
  getrlimit(RLIMIT_FSIZE, &original);
  auto limit = [&](size_t bytes) {
    rlimit r = original;
    r.rlim_cur = rlim_t(bytes);
    ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &r), 0);
  };
  auto unlimit = [&] { setrlimit(RLIMIT_FSIZE, &original); };
  for (const auto& w : writers()) {
    int failures = 0, successes = 0;
    check_fill_levels(w, d, limit, unlimit, true, &failures, &successes);
    EXPECT_GE(failures, 15) << w.name;
    EXPECT_GE(successes, 4) << w.name;
  }
  unlimit();
  sigaction(SIGXFSZ, &previous, nullptr);
  fs::remove_all(d);
}

TEST(AtomicFiles, FullTmpfsAtManyLevels) {
  const fs::path d = fs::temp_directory_path() / "adlayer_test_atomic_tmpfs";
  fs::create_directories(d);
  if (geteuid() != 0 || mount("tmpfs", d.c_str(), "tmpfs", 0, "size=256k") != 0)
    GTEST_SKIP() << "mounting a tmpfs is not permitted here (the RLIMIT_FSIZE test covers it)";
  const fs::path filler = d / "filler";
  auto fill = [&](size_t room) {  // leave about `room` bytes free
    fs::remove(filler);
    const size_t free_bytes = size_t(fs::space(d).available);  // the old file in place
    const size_t size = free_bytes > room ? free_bytes - room : 0;
    std::ofstream(filler, std::ios::binary) << std::string(size, 'x');
  };
  auto unfill = [&] { fs::remove(filler); };
  for (const auto& w : writers()) {
    int failures = 0, successes = 0;
    check_fill_levels(w, d, fill, unfill, false, &failures, &successes);
    EXPECT_GE(failures, 5) << w.name;  // tmpfs rounds to pages: fewer distinct levels
    EXPECT_GE(successes, 1) << w.name;
  }
  umount(d.c_str());
  fs::remove_all(d);
}

TEST(AtomicFiles, StaleTemporariesOfDeadProcessesAreRemoved) {
  const fs::path d = fs::temp_directory_path() / "adlayer_test_atomic_stale";
  fs::remove_all(d);
  fs::create_directories(d);
  const pid_t dead = fork();
  if (dead == 0) _exit(0);
  waitpid(dead, nullptr, 0);  // a pid that is gone
  const std::string stale = io::temporary_name((d / "a.h5").string(), dead);
  const std::string stale_movie = io::temporary_name((d / "m.mp4").string(), dead, true);
  const std::string live = io::temporary_name((d / "b.h5").string(), long(getppid()));
  for (const auto& f : {stale, stale_movie, live, (d / "notes.tmp-x").string(), (d / "keep.csv").string()})
    std::ofstream(f) << "partial";
  EXPECT_EQ(fs::path(stale_movie).extension(), ".mp4");
  EXPECT_EQ(io::remove_stale_temporaries(d.string()), 2);
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_FALSE(fs::exists(stale_movie));
  EXPECT_TRUE(fs::exists(live));                 // its process is alive
  EXPECT_TRUE(fs::exists(d / "notes.tmp-x"));    // not a pid
  EXPECT_TRUE(fs::exists(d / "keep.csv"));
  fs::remove_all(d);
}
