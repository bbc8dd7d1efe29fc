// End-to-end: the adlayer binary's fd command, its files, and its refusal of bad input.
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
Result run(const std::string& args) { return adl::testing::run_adlayer(args); }
fs::path temp_dir(const std::string& name) { return adl::testing::unique_temp_dir(name); }
}  // namespace

TEST(CliFd, WritesProfilesSummaryAndHdf5) {
  const fs::path out = temp_dir("fd_ok");
  const Result r = run("fd --set fd_points=400 --times 0,1,3 --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* t : {"0", "1", "3"}) {
    const fs::path f = out / ("fd_t" + std::string(t) + ".csv");
    ASSERT_TRUE(fs::exists(f)) << f;
    std::string comment;
    const adl::io::Table table = adl::io::read_table_csv(f.string(), &comment);
    EXPECT_EQ(comment.rfind("# t_tilde=" + std::string(t) + " t_yr=", 0), 0u) << comment;
    for (const char* col : {"z_tilde", "rho_tilde", "B_tilde", "vd_tilde"})
      EXPECT_NO_THROW(adl::io::column(table, col)) << col;
    EXPECT_EQ(table.rows.size(), 400u);
    const auto z = adl::io::column(table, "z_tilde");
    EXPECT_EQ(z.front(), 0.0);  // from the mid-plane outward
    for (size_t i = 1; i < z.size(); ++i) ASSERT_GT(z[i], z[i - 1]);
  }
  const adl::io::Table s = adl::io::read_table_csv((out / "fd_summary.csv").string());
  for (const char* col : {"t_tilde", "B_c", "rho_c", "flux", "z_half"})
    EXPECT_NO_THROW(adl::io::column(s, col)) << col;
  EXPECT_EQ(s.rows.size(), 3u);
  // The t_yr of the comment line follows the time unit 5.379e4 yr of the paper's case.
  std::string comment;
  adl::io::read_table_csv((out / "fd_t1.csv").string(), &comment);
  const double t_yr = std::stod(comment.substr(comment.find("t_yr=") + 5));
  EXPECT_NEAR(t_yr / 5.379e4, 1.0, 1e-3);
  EXPECT_TRUE(fs::exists(out / "fd.h5"));
  fs::remove_all(out);
}

TEST(CliFd, YearsSuffixConvertsToTildeTime) {
  const fs::path out = temp_dir("fd_yr");
  const Result r = run("fd --set fd_points=200 --times 5.379e4yr --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.output;
  const adl::io::Table s = adl::io::read_table_csv((out / "fd_summary.csv").string());
  EXPECT_NEAR(adl::io::column(s, "t_tilde").at(0), 1.0, 1e-3);
  fs::remove_all(out);
}

struct BadInput {
  std::string args;
  std::string must_mention;
};
class CliFdRejects : public ::testing::TestWithParam<BadInput> {};

TEST_P(CliFdRejects, WithAClearMessageAndNonZeroExit) {
  const fs::path out = temp_dir("fd_bad");
  const BadInput b = GetParam();
  const Result r = run("fd " + b.args + " --out " + out.string());
  EXPECT_NE(r.code, 0) << r.output;
  EXPECT_NE(r.output.find(b.must_mention), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out / "fd_summary.csv"));
}
INSTANTIATE_TEST_SUITE_P(
    Cases, CliFdRejects,
    ::testing::Values(BadInput{"--set alpah0=2 --times 1", "did you mean 'alpha0'"},
                      BadInput{"--set alpha0=-1 --times 1", "allowed is a real number in [0, 100]"},
                      BadInput{"--set rho0=dense --times 1", "'rho0' = 'dense' is not a number"},
                      BadInput{"--set fd_points=10.5 --times 1", "fd_points"},
                      BadInput{"--times 1,abc", "--times: 'abc'"},
                      BadInput{"--set alpha0=2", "--times"},
                      BadInput{"--times 1 --bogus 3", "unknown option '--bogus'"}));

TEST(CliFd, UnwritableOutputFolderIsAnError) {
  const Result r = run("fd --times 1 --out /proc/adlayer_cannot_write_here");
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.output.find("/proc/adlayer_cannot_write_here"), std::string::npos) << r.output;
}

TEST(CliFd, UnknownCommandIsAnError) {
  const Result r = run("frobnicate");
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.output.find("unknown command 'frobnicate'"), std::string::npos) << r.output;
}

TEST(CliGrid, DrawsItsLastFrameThroughTheSharedRunner) {
  const fs::path out = temp_dir("grid_png");
  const Result r = run("grid --set grid_points=200 --set grid_edge=truncated --times 0.1 --out " +
                       out.string() + " --png " + (out / "last.png").string());
  ASSERT_EQ(r.code, 0) << r.output;
  std::ifstream png(out / "last.png", std::ios::binary);
  char magic[8] = {};
  png.read(magic, 8);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");
  EXPECT_TRUE(fs::exists(out / "grid_t0.1.csv"));
  EXPECT_TRUE(fs::exists(out / "grid_summary.csv"));
}

TEST(CliSph, FramesEveryFrameDtAndEveryKSteps) {
  const fs::path out = temp_dir("sph_frames");
  Result r = run("sph --set sph_particles=200 --times 0.02,0.04 --out " + out.string() +
                 " --frames " + (out / "f").string() + " --layout full --frame-dt 0.02");
  ASSERT_EQ(r.code, 0) << r.output;
  size_t n = 0;
  for (const auto& e : fs::directory_iterator(out / "f")) n += e.path().extension() == ".png";
  EXPECT_EQ(n, 3u);  // t~ = 0, 0.02, 0.04
  const fs::path out2 = temp_dir("sph_every");
  r = run("sph --set sph_particles=200 --times 0.04 --out " + out2.string() + " --frames " +
          (out2 / "f").string() + " --frame-every 25");
  ASSERT_EQ(r.code, 0) << r.output;
  // "sph: t~ = 0.04 ... steps = N ..." (the summary's limiter column is text)
  const size_t at = r.output.find("steps = ");
  ASSERT_NE(at, std::string::npos) << r.output;
  const long steps = std::stol(r.output.substr(at + 8));
  n = 0;
  for (const auto& e : fs::directory_iterator(out2 / "f")) n += e.path().extension() == ".png";
  EXPECT_EQ(long(n), steps / 25) << steps << " steps";
}
