// The adlayer grid and compare commands, run as the binary (ADL_BINARY; build the adlayer
// target first).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "solver/io/csv.hpp"
#include "solver/core/params.hpp"
#include "solver/physics/layer.hpp"
#include "tests/run_binary.hpp"

using namespace adl;
namespace fs = std::filesystem;

namespace {
using Result = adl::testing::CommandResult;

Result run_adlayer(const std::string& args) {
  if (!fs::exists(ADL_BINARY)) {
    ADD_FAILURE() << ADL_BINARY << " not found: build the adlayer target before these tests";
    return {-1, ""};
  }
  return adl::testing::run_adlayer(args);
}

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("adl_grid_tests_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// Initial-state profile, B scaled by (1 + bump).
void write_initial_profile(const fs::path& path, double bump) {
  Profile p;
  for (int i = 0; i <= 200; ++i) {
    const double z = 0.05 * i;
    p.z.push_back(z);
    p.sigma.push_back(layer::initial_sigma(z, 1.0));
    p.rho.push_back(layer::initial_rho(z, 1.0));
    p.B.push_back((1 + bump) * layer::initial_B(z, 1.0));
    p.vd.push_back(layer::initial_vd(z, 1.0, 0.0));
    p.v.push_back(0.0);
  }
  io::write_profile_csv(path.string(), p, Params{}.tilde_units());
}
}  // namespace

TEST(GridCommand, WritesProfilesSummaryAndHdf5) {
  const fs::path out = scratch("run");
  const Result r = run_adlayer("grid --set grid_points=200 --set grid_edge=truncated --times 0.1,0.2 --out " +
                               out.string());
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* f : {"grid_t0.1.csv", "grid_t0.2.csv", "grid_summary.csv", "grid.h5"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  std::ifstream in(out / "grid_t0.2.csv");
  std::string first, header;
  std::getline(in, first);
  std::getline(in, header);
  EXPECT_EQ(first.rfind("# t_tilde=0.2 t_yr=", 0), 0u) << first;
  for (const char* col : {"z_tilde", "rho_tilde", "B_tilde", "vd_tilde", "v_tilde"})
    EXPECT_NE(header.find(col), std::string::npos) << col;
  const io::Table summary = io::read_table_csv((out / "grid_summary.csv").string());
  ASSERT_EQ(summary.rows.size(), 2u);
  const std::vector<double> rho_c = io::column(summary, "rho_c");
  EXPECT_GT(rho_c[1], rho_c[0]);  // the layer contracts as flux leaks out
}

TEST(GridCommand, BadInputGivesAMessageAndNonZeroExit) {
  const fs::path out = scratch("bad");
  Result r = run_adlayer("grid --set grid_points=3 --times 1 --out " + out.string());
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.output.find("grid_points"), std::string::npos) << r.output;
  r = run_adlayer("grid --set grid_edge=open --times 1 --out " + out.string());
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.output.find("surface"), std::string::npos) << r.output;
  r = run_adlayer("grid --out " + out.string());
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.output.find("--times"), std::string::npos) << r.output;
}

TEST(CompareCommand, ExitsNonZeroAboveTolerance) {
  const fs::path dir = scratch("compare");
  write_initial_profile(dir / "a.csv", 0.0);
  write_initial_profile(dir / "b.csv", 1e-3);
  const std::string a = (dir / "a.csv").string(), b = (dir / "b.csv").string();
  Result r = run_adlayer("compare " + a + " " + a + " --tol 1e-12");
  EXPECT_EQ(r.code, 0) << r.output;
  // B differs by 1e-3 relative: L1_rel = 1e-3; rho does not differ.
  r = run_adlayer("compare " + b + " " + a + " --fields B_tilde --norm L1_rel --tol 2e-3");
  EXPECT_EQ(r.code, 0) << r.output;
  r = run_adlayer("compare " + b + " " + a + " --fields B_tilde --norm L1_rel --tol 5e-4");
  EXPECT_NE(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("ABOVE TOL"), std::string::npos) << r.output;
  r = run_adlayer("compare " + b + " " + a + " --fields rho_tilde,vd_tilde --zmax 4 --tol 1e-12");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("vd_tilde"), std::string::npos) << r.output;
}

TEST(CompareCommand, BadInputGivesAMessageAndNonZeroExit) {
  const fs::path dir = scratch("compare_bad");
  write_initial_profile(dir / "a.csv", 0.0);
  const std::string a = (dir / "a.csv").string();
  Result r = run_adlayer("compare " + a);
  EXPECT_NE(r.code, 0);
  r = run_adlayer("compare " + a + " " + a + " --fields no_such_column");
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.output.find("no_such_column"), std::string::npos) << r.output;
  r = run_adlayer("compare " + a + " " + (dir / "missing.csv").string());
  EXPECT_NE(r.code, 0);
  r = run_adlayer("compare " + a + " " + a + " --tol -1");
  EXPECT_NE(r.code, 0);
  r = run_adlayer("compare " + a + " " + a + " --norm L7");
  EXPECT_NE(r.code, 0);
}
