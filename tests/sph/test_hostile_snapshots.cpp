// Hostile snapshots: a restart file is outside input. Forged fields (NaN, negative or huge
// times and counts, band bounds of the implicit Jacobian outside the matrix, odd
// bared_events, a forged extent), /state as a dataset, byte flips and truncations: each is
// refused with a std::runtime_error (naming the field where one is forged), never a crash,
// a bad_alloc or an H5::Exception.
#include <gtest/gtest.h>

#include <H5Cpp.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <random>

#include "solver/fd/fd_solver.hpp"
#include "solver/grid/grid_solver.hpp"
#include "solver/io/hdf5_file.hpp"
#include "solver/io/snapshot_h5.hpp"
#include "solver/sph/sph_solver.hpp"

using namespace adl;
namespace fs = std::filesystem;

namespace {
fs::path dir() {
  const fs::path d = fs::temp_directory_path() / "adlayer_test_hostile";
  fs::create_directories(d);
  return d;
}

Params sph_params() {
  Params p;
  p.set("sph_particles", 200.0);
  p.set("sph_timestep", std::string("implicit"));  // the kept Jacobian is in the snapshot
  return p;
}

// read + a solver of the snapshot's kind + restore, as Run::load_snapshot does
void restore_file(const std::string& path) {
  const io::Snapshot s = io::read_snapshot(path);
  if (s.state.solver == "fd") {
    FdSolver f(FdConfig::from(s.params));
    f.restore(s.state);
  } else if (s.state.solver == "grid") {
    GridSolver g(GridConfig::from(s.params));
    g.restore(s.state);
  } else if (s.state.solver == "sph") {
    sph::SphSolver sph(s.params);
    sph.restore(s.state);
  } else {
    throw std::runtime_error("unknown solver " + s.state.solver);
  }
}

// The message of the runtime_error restoring `path` throws; fails the test on success or on
// any other exception.
std::string refusal(const std::string& path) {
  try {
    restore_file(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not a runtime_error: " << e.what();
    return "";
  } catch (...) {
    ADD_FAILURE() << "a non-std exception escaped (H5::Exception?)";
    return "";
  }
  ADD_FAILURE() << path << " was accepted";
  return "";
}

struct Forgery {
  std::string field;  // expected in the message
  std::function<void(SolverState&)> forge;
};

void set_scalar(SolverState& st, const std::string& name, double v) {
  for (auto& [k, x] : st.scalars)
    if (k == name) x = v;
}
std::vector<double>& array(SolverState& st, const std::string& name) {
  for (auto& [k, a] : st.arrays)
    if (k == name) return a;
  throw std::logic_error("no array " + name);
}

const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

int check_forgeries(const io::Snapshot& good, const std::vector<Forgery>& forgeries) {
  int refused = 0;
  const std::string path = (dir() / (good.state.solver + "_forged.h5")).string();
  for (const auto& f : forgeries) {
    io::Snapshot bad = good;
    f.forge(bad.state);
    io::write_snapshot(path, bad);
    const std::string msg = refusal(path);
    EXPECT_NE(msg.find(f.field), std::string::npos) << "forged " << f.field << ": " << msg;
    if (msg.find(f.field) != std::string::npos) ++refused;
  }
  fs::remove(path);
  return refused;
}

std::vector<Forgery> time_and_count_forgeries(const std::string& t, const std::string& steps) {
  std::vector<Forgery> v;
  for (double x : {kNaN, -1.0, 1e300, kInf})
    v.push_back({t, [=](SolverState& st) { set_scalar(st, t, x); }});
  for (double x : {1e300, -3.0, 2.5, kNaN})
    v.push_back({steps, [=](SolverState& st) { set_scalar(st, steps, x); }});
  return v;
}
}  // namespace

TEST(HostileSnapshot, ForgedFdFieldsAreRefusedByName) {
  Params p;
  p.set("fd_points", 200.0);
  FdSolver s(FdConfig::from(p));
  s.advance_to(0.5);
  const io::Snapshot good{s.snapshot(), p, "", "test", {{0.1, "x"}}};
  auto forgeries = time_and_count_forgeries("t_tilde", "steps");
  forgeries.push_back({"newton_total", [](SolverState& st) { set_scalar(st, "newton_total", 1e300); }});
  forgeries.push_back({"dt_max", [](SolverState& st) { set_scalar(st, "dt_max", kNaN); }});
  forgeries.push_back({"phi_prev", [](SolverState& st) { array(st, "phi_prev")[3] = kNaN; }});
  EXPECT_EQ(check_forgeries(good, forgeries), int(forgeries.size()));
}

TEST(HostileSnapshot, ForgedGridFieldsAreRefusedByName) {
  Params p;
  p.set("grid_points", 100.0);
  GridSolver s(GridConfig::from(p));
  s.advance_to(0.05);
  const io::Snapshot good{s.snapshot(), p, "", "test", {}};
  auto forgeries = time_and_count_forgeries("t_tilde", "steps");
  forgeries.push_back({"last_iterations", [](SolverState& st) { set_scalar(st, "last_iterations", -1e300); }});
  forgeries.push_back({"history_valid", [](SolverState& st) { set_scalar(st, "history_valid", 0.5); }});
  forgeries.push_back({"time_ratio", [](SolverState& st) { set_scalar(st, "time_ratio", kInf); }});
  EXPECT_EQ(check_forgeries(good, forgeries), int(forgeries.size()));
}

TEST(HostileSnapshot, ForgedSphFieldsAreRefusedByName) {
  const Params p = sph_params();
  sph::SphSolver s(p);
  s.advance_to(0.01);
  const io::Snapshot good{s.snapshot(), p, "", "test", {}};
  ASSERT_GT(good.state.array("implicit_jacobian").size(), 5u) << "no kept Jacobian to forge";
  {  // the untouched snapshot restores
    const std::string path = (dir() / "sph_good.h5").string();
    io::write_snapshot(path, good);
    EXPECT_NO_THROW(restore_file(path));
    fs::remove(path);
  }
  auto forgeries = time_and_count_forgeries("t_code", "steps");
  const std::string jac = "implicit_jacobian";
  auto jacobian = [jac](std::function<void(std::vector<double>&, size_t)> f) {
    return Forgery{jac, [=](SolverState& st) {
                     auto& j = array(st, jac);
                     f(j, size_t(j[0]));
                   }};
  };
  forgeries.push_back(jacobian([](std::vector<double>& j, size_t) { j[5] = -5.0; }));          // first < 0
  forgeries.push_back(jacobian([](std::vector<double>& j, size_t n) { j[5 + n] = 1e9; }));       // last >= n
  forgeries.push_back(jacobian([](std::vector<double>& j, size_t n) { j[5 + 2 * n - 1] = 1e300; }));
  forgeries.push_back(jacobian([](std::vector<double>& j, size_t n) { j[5 + n / 2] = 0.5; }));   // not whole
  forgeries.push_back(jacobian([](std::vector<double>& j, size_t) { j[0] = 1e300; }));            // n
  forgeries.push_back(jacobian([](std::vector<double>& j, size_t) { j[1] = -1.0; }));             // w
  forgeries.push_back(jacobian([](std::vector<double>& j, size_t) { j.back() = kNaN; }));
  forgeries.push_back(jacobian([](std::vector<double>& j, size_t) { j.pop_back(); }));
  forgeries.push_back({"bared_events", [](SolverState& st) { array(st, "bared_events") = {0.1, 3, 7}; }});
  forgeries.push_back({"bared_events", [](SolverState& st) { array(st, "bared_events") = {0.1, 1e300, 7, 0.5}; }});
  forgeries.push_back({"i_id", [](SolverState& st) { array(st, "i_id")[0] = 1e300; }});
  forgeries.push_back({"n_flag", [](SolverState& st) { array(st, "n_flag")[0] = 7; }});
  forgeries.push_back({"implicit_ids", [](SolverState& st) { array(st, "implicit_ids").assign(3, 1e300); }});
  forgeries.push_back({"n_z", [](SolverState& st) { array(st, "n_z")[1] = kNaN; }});
  forgeries.push_back({"i_B", [](SolverState& st) { array(st, "i_B").pop_back(); }});
  forgeries.push_back({"escaped", [](SolverState& st) { set_scalar(st, "escaped", 1e300); }});
  forgeries.push_back({"implicit_history", [](SolverState& st) { set_scalar(st, "implicit_history", 2.0); }});
  forgeries.push_back({"term_sound", [](SolverState& st) { set_scalar(st, "term_sound", kNaN); }});
  const int refused = check_forgeries(good, forgeries);
  EXPECT_EQ(refused, int(forgeries.size()));
  std::printf("refused %d of %zu forged sph snapshots\n", refused, forgeries.size());
}

TEST(HostileSnapshot, StateAsDatasetForgedExtentAndBadLogAreRefused) {
  Params p;
  p.set("fd_points", 100.0);
  const std::string path = (dir() / "odd.h5").string();
  {  // /state a dataset with a solver attribute
    io::H5Writer h5(path);
    h5.dataset("/state", {1, 2, 3}, "1", "not a group");
    h5.attribute("/state", "solver", std::string("fd"));
    h5.commit();
  }
  EXPECT_NE(refusal(path).find("/state"), std::string::npos);
  {  // a dataset claiming 2^40 doubles (no storage allocated) where an array belongs
    FdSolver s(FdConfig::from(p));
    io::write_snapshot(path, {s.snapshot(), p, "", "test", {}});
    H5::H5File f(path, H5F_ACC_RDWR);
    f.unlink("/state/phi_prev");
    hsize_t dims[1] = {hsize_t(1) << 40};
    H5::DataSpace space(1, dims);
    H5::DSetCreatPropList plist;
    plist.setAllocTime(H5D_ALLOC_TIME_LATE);
    f.createDataSet("/state/phi_prev", H5::PredType::NATIVE_DOUBLE, space, plist);
  }
  const std::string extent = refusal(path);
  EXPECT_NE(extent.find("phi_prev"), std::string::npos) << extent;
  EXPECT_NE(extent.find("claims"), std::string::npos) << extent;
  {  // a log entry whose time is not a number
    FdSolver s(FdConfig::from(p));
    io::write_snapshot(path, {s.snapshot(), p, "", "test", {{0.0, "ok"}}});
    H5::H5File f(path, H5F_ACC_RDWR);
    f.unlink("/log");
    const char entries[2][16] = {"t~=0.5: fine", "t~=zz: forged"};
    hsize_t dims[1] = {2};
    H5::StrType type(H5::PredType::C_S1, 16);
    f.createDataSet("/log", type, H5::DataSpace(1, dims)).write(entries, type);
  }
  const std::string log = refusal(path);
  EXPECT_NE(log.find("/log entry 1"), std::string::npos) << log;
  EXPECT_EQ(log.find("stod"), std::string::npos) << log;
  fs::remove(path);
}

// Files before the log dataset held one attribute per entry under the group /log: still read.
TEST(HostileSnapshot, OldAttributeLogIsStillRead) {
  Params p;
  p.set("fd_points", 100.0);
  FdSolver s(FdConfig::from(p));
  const std::string path = (dir() / "old_log.h5").string();
  io::write_snapshot(path, {s.snapshot(), p, "", "test", {}});
  {
    H5::H5File f(path, H5F_ACC_RDWR);
    H5::Group g = f.createGroup("/log");
    for (const char* e : {"t~=0.25: set alpha0 = 2", "t~=1.5: set ion_c = 3e-17"}) {
      const std::string key = e[3] == '0' ? "0000" : "0001";
      H5::StrType type(H5::PredType::C_S1, std::string(e).size());
      g.createAttribute(key, type, H5::DataSpace()).write(type, std::string(e));
    }
  }
  const io::Snapshot back = io::read_snapshot(path);
  ASSERT_EQ(back.log.size(), 2u);
  EXPECT_EQ(back.log[0].t_tilde, 0.25);
  EXPECT_EQ(back.log[0].text, "set alpha0 = 2");
  EXPECT_EQ(back.log[1].t_tilde, 1.5);
  fs::remove(path);
}

// Byte flips and truncations of a real sph snapshot (with the Jacobian): either refused with a
// runtime_error naming the file or (a flip in a value) restored; never a crash or another
// exception.
TEST(HostileSnapshot, FlippedAndTruncatedFilesNeverCrash) {
  const Params p = sph_params();
  sph::SphSolver s(p);
  s.advance_to(0.005);
  const std::string good = (dir() / "flip_good.h5").string();
  io::write_snapshot(good, {s.snapshot(), p, "", "test", {{0.001, "entry"}}});
  std::string bytes;
  {
    std::ifstream in(good, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  ASSERT_GT(bytes.size(), 4096u);
  const std::string path = (dir() / "flip.h5").string();
  std::mt19937 rng(20);
  int refused = 0, accepted = 0;
  auto attempt = [&](const std::string& content) {
    std::ofstream(path, std::ios::binary | std::ios::trunc) << content;
    try {
      restore_file(path);
      ++accepted;
    } catch (const std::runtime_error& e) {
      ++refused;
    } catch (...) {
      ADD_FAILURE() << "not a runtime_error";
    }
  };
  // flips: every 512th byte of the first 8 KiB (the metadata) and random ones after
  for (size_t at = 0; at < 8192 && at < bytes.size(); at += 512) {
    std::string b = bytes;
    b[at] = char(~b[at]);
    attempt(b);
  }
  for (int k = 0; k < 16; ++k) {
    std::string b = bytes;
    const size_t at = std::uniform_int_distribution<size_t>(0, b.size() - 1)(rng);
    b[at] = char(b[at] ^ (1 << (k % 8)));
    attempt(b);
  }
  for (size_t len : {size_t(0), size_t(7), size_t(100), size_t(2048), bytes.size() / 2, bytes.size() - 1}) {
    const int before = refused;
    attempt(bytes.substr(0, len));
    EXPECT_EQ(refused, before + 1) << "a file truncated to " << len << " bytes was accepted";
  }
  std::printf("byte flips and truncations: %d refused, %d restored (a flip in a value)\n", refused, accepted);
  fs::remove(path);
  fs::remove(good);
}
