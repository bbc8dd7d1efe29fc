// Snapshots: an interrupted and restarted run is bit-for-bit the uninterrupted one;
// a corrupt or foreign file is refused with a message naming it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "solver/fd/fd_solver.hpp"
#include "solver/io/profile_h5.hpp"
#include "solver/io/snapshot_h5.hpp"

using namespace adl;
namespace fs = std::filesystem;

namespace {
fs::path temp(const std::string& name) { return fs::temp_directory_path() / ("adlayer_" + name); }
}  // namespace

TEST(Snapshot, FdRestartIsExact) {
  Params p;
  p.set("fd_points", 500.0);
  p.set("alpha0", 2.0);
  FdSolver straight(FdConfig::from(p));  // same output stops, never interrupted
  straight.advance_to(1.0);
  straight.advance_to(3.0);

  FdSolver first(FdConfig::from(p));
  first.advance_to(1.0);
  io::Snapshot snap{first.snapshot(), p, "test-scene", "adlayer test", {{0.5, "set alpha0=2"}}};
  const std::string path = temp("snap.h5").string();
  io::write_snapshot(path, snap);

  const io::Snapshot back = io::read_snapshot(path);
  EXPECT_EQ(back.params.real("alpha0"), 2.0);
  EXPECT_EQ(back.params.integer("fd_points"), 500);
  EXPECT_EQ(back.scene, "test-scene");
  ASSERT_EQ(back.log.size(), 1u);
  EXPECT_EQ(back.log[0].text, "set alpha0=2");
  EXPECT_DOUBLE_EQ(back.log[0].t_tilde, 0.5);
  FdSolver resumed(FdConfig::from(back.params));
  resumed.restore(back.state);
  EXPECT_EQ(resumed.time(), 1.0);
  resumed.advance_to(3.0);
  const Profile a = straight.profile(), b = resumed.profile();
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a.B[i], b.B[i]) << "node " << i;
  EXPECT_EQ(straight.diagnostics().steps, resumed.diagnostics().steps);
  fs::remove(path);
}

TEST(Snapshot, MismatchedGridIsRefused) {
  Params p;
  p.set("fd_points", 300.0);
  FdSolver s(FdConfig::from(p));
  const SolverState st = s.snapshot();
  p.set("fd_points", 400.0);
  FdSolver other(FdConfig::from(p));
  EXPECT_THROW(other.restore(st), std::runtime_error);
}

TEST(Snapshot, CorruptFileIsRefusedWithItsName) {
  const std::string path = temp("corrupt.h5").string();
  {
    std::ofstream f(path);
    f << "this is not an HDF5 file";
  }
  try {
    io::read_snapshot(path);
    FAIL() << "corrupt file accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  fs::remove(path);
}

TEST(Snapshot, ProfileFileIsNotASnapshot) {
  const std::string path = temp("profiles.h5").string();
  Params p;
  p.set("fd_points", 100.0);
  FdSolver s(FdConfig::from(p));
  io::write_profiles_h5(path, "fd", {s.profile()}, io::Table{{"t_tilde"}, {{0.0}}}, p, "test");
  try {
    io::read_snapshot(path);
    FAIL() << "profile file accepted as a snapshot";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("not an adlayer snapshot"), std::string::npos) << e.what();
  }
  fs::remove(path);
}
