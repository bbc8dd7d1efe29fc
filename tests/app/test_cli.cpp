// The command line on CLI11 (issue 16): every command's help (options with defaults, units and
// choices, examples), adlayer --version, the command list, exit statuses (usage 2), and strict
// numbers refused with the option named.
#include <gtest/gtest.h>

#include <string>

#include "tests/run_binary.hpp"

namespace {
using Result = adl::testing::CommandResult;
Result run(const std::string& args) { return adl::testing::run_adlayer(args); }
bool has(const Result& r, const std::string& text) { return r.output.find(text) != std::string::npos; }

const char* const kCommands[] = {"fd", "grid", "sph", "sph2d", "run", "console", "figures", "compare",
                                 "params", "linear", "stability", "bench", "render-bench",
                                 "view", "sweep"};
}  // namespace

TEST(Cli, EveryCommandHasHelpWithUsageAndExamples) {
  for (const char* c : kCommands) {
    const Result r = run(std::string(c) + " --help");
    EXPECT_EQ(r.code, 0) << c << "\n" << r.output;
    EXPECT_TRUE(has(r, std::string("usage: adlayer ") + c)) << r.output;
    EXPECT_TRUE(has(r, "Examples:\n  adlayer " + std::string(c))) << r.output;
    EXPECT_TRUE(has(r, "-h,--help")) << r.output;
  }
}

TEST(Cli, HelpShowsDefaultsUnitsAndChoices) {
  const Result fd = run("fd --help");
  EXPECT_TRUE(has(fd, "--fps INT:INT in 1..240=25")) << fd.output;   // range and default
  EXPECT_TRUE(has(fd, "paper-fig3")) << fd.output;                   // the layouts
  EXPECT_TRUE(has(fd, "{tilde,physical}")) << fd.output;             // the units
  EXPECT_TRUE(has(fd, "'yr' suffix")) << fd.output;                  // the time unit
  EXPECT_TRUE(has(fd, "--quiet")) << fd.output;
  const Result linear = run("linear --help");
  EXPECT_TRUE(has(linear, "{frozen,drift,both}=both")) << linear.output;
  EXPECT_TRUE(has(linear, "{even,odd,both}=both")) << linear.output;
  EXPECT_TRUE(has(linear, "=100")) << linear.output;  // --nz
  const Result bench = run("bench --help");
  EXPECT_TRUE(has(bench, "{sph,grid,fd,all}=sph")) << bench.output;
  // `adlayer help COMMAND` is the same help
  const Result help_fd = run("help fd");
  EXPECT_EQ(help_fd.code, 0);
  EXPECT_EQ(help_fd.output, fd.output);
}

TEST(Cli, VersionNamesCommitBuildAndLibraries) {
  const Result r = run("--version");
  EXPECT_EQ(r.code, 0) << r.output;
  for (const char* k : {"adlayer 0.", "git commit", "build type", "HDF5        1.", "Lua         Lua 5.4",
                        "Dear ImGui  1.", "OSMesa      API ", "CLI11       2."})
    EXPECT_TRUE(has(r, k)) << k << "\n" << r.output;
}

TEST(Cli, ListsTheCommands) {
  const Result help = run("help");
  EXPECT_EQ(help.code, 0);
  const Result none = run("");
  EXPECT_EQ(none.code, 2);  // no command is a usage error, with the list
  for (const char* c : kCommands) {
    EXPECT_TRUE(has(help, std::string("\n  ") + c + " ")) << c << "\n" << help.output;
    EXPECT_TRUE(has(none, std::string("\n  ") + c + " ")) << c;
  }
  EXPECT_EQ(run("help frobnicate").code, 2);
}

struct BadOption {
  std::string args, must_mention;
};
class CliRefuses : public ::testing::TestWithParam<BadOption> {};

TEST_P(CliRefuses, WithExitTwoNamingTheOption) {
  const BadOption b = GetParam();
  const Result r = run(b.args);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(has(r, b.must_mention)) << r.output;
  EXPECT_TRUE(has(r, "usage: adlayer ")) << r.output;
}
INSTANTIATE_TEST_SUITE_P(
    Cases, CliRefuses,
    ::testing::Values(
        BadOption{"fd --times 1 --out /tmp/adl_x --fps abc", "--fps: 'abc' is not a number"},
        BadOption{"fd --times 1 --out /tmp/adl_x --fps 0x10", "--fps: '0x10' is not a number"},
        BadOption{"fd --times 1 --out /tmp/adl_x --fps 1.5", "--fps: '1.5' is not an integer"},
        BadOption{"fd --times 1 --out /tmp/adl_x --fps 241", "--fps: '241' is out of range"},
        BadOption{"sph --times 1 --out /tmp/adl_x --frame-every 0", "--frame-every"},
        BadOption{"grid --times 1 --out /tmp/adl_x --layout nonsense", "--layout: 'nonsense' is not allowed; allowed are profiles"},
        BadOption{"fd --times 1 --out /tmp/adl_x --units si", "--units: 'si' is not allowed; allowed are tilde, physical"},
        BadOption{"fd --times 1 --out /tmp/adl_x --size 100", "--size: '100' is not a frame size"},
        BadOption{"fd --times 1 --out /tmp/adl_x --warn-wall -1", "--warn-wall"},
        BadOption{"compare a.csv b.csv --zmax inf", "--zmax: 'inf' is not a number"},
        BadOption{"compare a.csv b.csv --norm L3", "--norm: 'L3' is not allowed"},
        BadOption{"linear --nz 10.5", "--nz: '10.5' is not an integer"},
        BadOption{"linear --z-max 1", "--z-max: '1' is out of range"},
        BadOption{"linear --flux both2", "--flux"},
        BadOption{"stability --N 1.5", "--N: '1.5' is not an integer"},
        BadOption{"stability --alpha0 1,nan", "--alpha0: 'nan' is not a number"},
        BadOption{"bench --repeats 0", "--repeats: '0' is out of range"},
        BadOption{"bench --methods rkl3", "--methods: 'rkl3' is not allowed"},
        BadOption{"render-bench --count 5", "--count"},
        BadOption{"params --bogus", "unknown option '--bogus'"},
        BadOption{"run --set alpha0=-1 fig3", "--set: "},
        BadOption{"fd --times", "--times"},
        BadOption{"figures --out /tmp/adl_x --png a.png", "unknown option '--png'"},
        BadOption{"sweep --out /tmp/adl_x --jobs 0 -- fd --times 1", "--jobs"}));
