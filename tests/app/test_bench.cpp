// adlayer bench and adlayer stability (issue 7) on tiny cases: the built binary writes its
// markdown table with numbers and the figure at the stated size; bad input exits non-zero
// with the allowed values; the stability matrix gives one row per run.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "../run_binary.hpp"

namespace {
using adl::testing::run_adlayer;
using adl::testing::unique_temp_dir;
namespace fs = std::filesystem;

std::string read_file(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

uint32_t big_endian(const std::string& s, size_t at) {
  return (uint32_t(uint8_t(s[at])) << 24) | (uint32_t(uint8_t(s[at + 1])) << 16) |
         (uint32_t(uint8_t(s[at + 2])) << 8) | uint32_t(uint8_t(s[at + 3]));
}

// Table rows (lines starting with "| ") that are not the header or the rule.
int count_rows(const std::string& md, const std::string& first_cell_pattern) {
  const std::regex row("^\\| " + first_cell_pattern + " \\|.*$");
  std::stringstream ss(md);
  std::string line;
  int n = 0;
  while (std::getline(ss, line))
    if (std::regex_match(line, row)) ++n;
  return n;
}

// Runs `adlayer ARGS --markdown FILE` in a fresh folder: the exit code, the output and the
// markdown written.
struct MarkdownRun {
  int code = 0;
  std::string output, markdown;
};
MarkdownRun run_to_markdown(const char* tag, const std::string& args) {
  const fs::path dir = unique_temp_dir(tag);
  fs::create_directories(dir);
  const fs::path md = dir / "table.md";
  const auto r = run_adlayer(args + " --markdown " + md.string());
  return {r.code, r.output, read_file(md)};
}

TEST(BenchCommand, SphTinyRunWritesTableAndFigure) {
  const fs::path dir = unique_temp_dir("bench");
  fs::create_directories(dir);
  const fs::path md = dir / "bench.md", png = dir / "speed.png";
  const auto r = run_adlayer("bench --solver sph --N 100 --methods rkl2 --t 0.05 --repeats 1 --markdown " +
                             md.string() + " --figure " + png.string() + " --size 800x500 --out " +
                             dir.string());
  if (r.output.find("built without the renderer") != std::string::npos)
    GTEST_SKIP() << "adlayer was built without the renderer";
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string text = read_file(md);
  // the reproduce command sits on top of the table
  EXPECT_NE(text.find("adlayer bench --solver sph --N 100 --methods rkl2"), std::string::npos) << text;
  EXPECT_LT(text.find("Reproduce"), text.find("| method | N | steps"));
  // one row: method, N, steps, wall, time per particle-step, error (a number), finished
  const std::regex row(
      "\\| rkl2 \\| 100 \\| [0-9][0-9 ]*( \\([0-9 ]+ RKL2 stages\\))? \\| [0-9.e+-]+ (s|ms|us) \\(1 run\\) \\| [0-9.e+-]+ (s|ms|us|ns) "
      "\\| [0-9.e+-]+ (s|ms|us|ns) \\| ([0-9.e+-]+) \\| finished \\|");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(text, m, row)) << text;
  const double error = std::stod(m[5].str());
  EXPECT_GT(error, 0.0);
  EXPECT_LT(error, 1.0);
  EXPECT_TRUE(fs::exists(dir / "bench.csv"));
  const std::string image = read_file(png);
  ASSERT_GT(image.size(), 24u);
  EXPECT_EQ(image.substr(1, 3), "PNG");
  EXPECT_EQ(big_endian(image, 16), 800u);  // IHDR width, height
  EXPECT_EQ(big_endian(image, 20), 500u);
}

TEST(BenchCommand, BadMethodNamesTheAllowedValues) {
  const auto r = run_adlayer("bench --solver sph --N 100 --methods rkl3 --t 0.05");
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.output.find("'rkl3'"), std::string::npos) << r.output;
  for (const char* m : {"paper", "diffusion", "rkl2"})
    EXPECT_NE(r.output.find(m), std::string::npos) << r.output;
}

TEST(BenchCommand, BadSolverAndNumbersExitNonZero) {
  EXPECT_NE(run_adlayer("bench --solver spx").code, 0);
  EXPECT_NE(run_adlayer("bench --N 10x").code, 0);
  EXPECT_NE(run_adlayer("bench --repeats 0").code, 0);
  EXPECT_NE(run_adlayer("bench --set sph_partcles=100").code, 0);
}

TEST(BenchCommand, StoppedRunIsARowNotACrash) {
  // a step budget far too small for the run: the solver refuses or stops with its message
  const MarkdownRun r = run_to_markdown(
      "bench_stop", "bench --solver sph --N 100 --methods diffusion --t 0.3 --repeats 1 "
                    "--set sph_max_steps=2");
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string& text = r.markdown;
  EXPECT_NE(text.find("sph_max_steps"), std::string::npos) << text;
  EXPECT_TRUE(text.find("| stopped: ") != std::string::npos ||
              text.find("| refused: ") != std::string::npos) << text;
}

TEST(BenchCommand, GridSweepAgainstItsFinestRun) {
  const MarkdownRun r =
      run_to_markdown("bench_grid", "bench --solver fd --N 100,200 --t 0.05 --repeats 1");
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string& text = r.markdown;
  EXPECT_EQ(count_rows(text, "fd"), 2) << text;
  EXPECT_NE(text.find("| reference |"), std::string::npos) << text;
}

TEST(StabilityCommand, QuickReducedMatrixGivesRows) {
  const MarkdownRun r =
      run_to_markdown("stability", "stability --quick --alpha0 1 --N 100 --C 1 --eps 0,1");
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string& text = r.markdown;
  EXPECT_NE(text.find("adlayer stability --quick"), std::string::npos) << text;
  EXPECT_EQ(count_rows(text, "[0-9]+"), 2) << text;
  // every row has one of the stated outcomes
  const std::regex outcome("\\| (finished|stopped|refused up front|not run to the end)");
  EXPECT_EQ(std::distance(std::sregex_iterator(text.begin(), text.end(), outcome),
                          std::sregex_iterator()), 2) << text;
  EXPECT_NE(text.find("2 runs:"), std::string::npos) << text;
}

TEST(StabilityCommand, BadOptionExitsNonZero) {
  const auto r = run_adlayer("stability --alpha0 x");
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.output.find("--alpha0"), std::string::npos) << r.output;
}

}  // namespace
