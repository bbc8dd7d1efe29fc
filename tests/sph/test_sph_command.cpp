// adlayer sph: files, their first lines and headers, and clear errors with non-zero exit.
// Runs the built binary (ADL_BINARY); skipped when it has not been built.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "tests/run_binary.hpp"

namespace {

std::string first_lines(const std::string& path, int n) {
  std::ifstream f(path);
  std::string line, out;
  for (int k = 0; k < n && std::getline(f, line); ++k) out += line + "\n";
  return out;
}

// adlayer ARGS with its output written to `log`; returns the exit status.
int run(const std::string& args, const std::string& log) {
  const adl::testing::CommandResult r = adl::testing::run_adlayer(args);
  std::ofstream(log) << r.output;
  return r.code;
}

}  // namespace

TEST(SphCommand, WritesSnapshotsSummaryAndHdf5) {
  if (!std::filesystem::exists(ADL_BINARY)) GTEST_SKIP() << "adlayer not built";
  const std::string dir = std::filesystem::temp_directory_path() / "adl_sph_command_test";
  std::filesystem::remove_all(dir);
  ASSERT_EQ(run("sph --set sph_particles=200 --times 0,0.01,500yr --out " + dir, dir + ".log"), 0)
      << first_lines(dir + ".log", 20);
  for (const char* t : {"0", "0.01"}) {
    for (const char* species : {"ions", "neutrals"}) {
      const std::string path = dir + "/sph_" + species + "_t" + t + ".csv";
      ASSERT_TRUE(std::filesystem::exists(path)) << path;
      const std::string head = first_lines(path, 2);
      EXPECT_EQ(head.rfind("# t_tilde=", 0), 0u) << head;
      EXPECT_NE(head.find(" t_yr="), std::string::npos);
      EXPECT_NE(head.find(" step="), std::string::npos);
      for (const char* col : {"z_tilde", "rho_tilde", "B_tilde", "vd_tilde", "mass", "h", "flag"})
        EXPECT_NE(head.find(col), std::string::npos) << col;
    }
  }
  const std::string summary = first_lines(dir + "/sph_summary.csv", 5);
  for (const char* col : {"t_tilde", "steps", "dt_tilde", "limiter", "neutral_mass", "flux",
                          "bared", "escaped", "com_z_tilde"})
    EXPECT_NE(summary.find(col), std::string::npos) << col;
  EXPECT_TRUE(std::filesystem::exists(dir + "/sph.h5"));
  std::filesystem::remove_all(dir);
}

TEST(SphCommand, BadInputGivesAMessageAndNonZeroExit) {
  if (!std::filesystem::exists(ADL_BINARY)) GTEST_SKIP() << "adlayer not built";
  const std::string log = std::filesystem::temp_directory_path() / "adl_sph_bad.log";
  EXPECT_NE(run("sph --set sph_particle=100 --times 1 --out /tmp/adl_sph_bad", log), 0);
  EXPECT_NE(first_lines(log, 5).find("did you mean 'sph_particles'"), std::string::npos);
  EXPECT_NE(run("sph --set sph_drift_formula=eq25 --times 1 --out /tmp/adl_sph_bad", log), 0);
  EXPECT_NE(run("sph --set sph_particles=200 --out /tmp/adl_sph_bad", log), 0);  // no --times
  EXPECT_NE(first_lines(log, 5).find("--times"), std::string::npos);
  EXPECT_NE(run("sph --set sph_particles=200 --set sph_timestep=paper --set sph_max_steps=100 "
                "--times 1 --out /tmp/adl_sph_bad", log), 0);
  EXPECT_NE(first_lines(log, 5).find("ion Alfven"), std::string::npos) << first_lines(log, 5);
  std::filesystem::remove_all("/tmp/adl_sph_bad");
}
