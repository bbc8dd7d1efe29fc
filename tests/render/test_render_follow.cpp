// "Follow ion ID" end to end through the binary: `adlayer sph --follow ID` (its history
// CSV, the printed state change, the frames), the Lua follow()/follow_history(), and the
// refusals (no such ion, a solver without particles).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/run_binary.hpp"

namespace {
namespace fs = std::filesystem;

using Result = adl::testing::CommandResult;

Result run(const std::string& args) {
  return adl::testing::run_command(std::string(ADL_BINARY) + " " + args);
}

fs::path temp_dir() {
  const fs::path d = fs::temp_directory_path() / ("adl_follow_" + adl::testing::test_tag() + "_" +
                                                  std::to_string(getpid()));
  fs::remove_all(d);
  return d;
}

std::vector<std::string> lines_of(const fs::path& path) {
  std::ifstream f(path);
  std::vector<std::string> v;
  for (std::string l; std::getline(f, l);) v.push_back(l);
  return v;
}

// The ion-escape scene's parameters (scenes/ion_escape.lua).
const char* kEscape = "--set ion_c_prime=0 --set sph_cloud_edge=3 --set sph_particles=600";

TEST(FollowIon, SphCommandWritesTheHistoryAndPrintsTheEscape) {
  const fs::path d = temp_dir();
  const Result r = run(std::string("sph ") + kEscape + " --times 0.1,0.25 --follow 14 --quiet" +
                       " --frames " + (d / "frames").string() + " --frame-count 2 --layout full --out " + d.string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("ion 14: cloud -> escaped at t~ = "), std::string::npos) << r.output;
  const auto rows = lines_of(d / "follow_ion_14.csv");
  ASSERT_GE(rows.size(), 10u);  // a sample every step until the escape
  EXPECT_EQ(rows[1], "t_tilde,z_tilde,B_tilde,vd_tilde,h_tilde,state");
  EXPECT_NE(rows[2].find(",cloud"), std::string::npos);
  EXPECT_NE(rows.back().find(",escaped"), std::string::npos);
  EXPECT_TRUE(fs::exists(d / "frames"));
  fs::remove_all(d);
}

TEST(FollowIon, RefusedForAnUnknownIonAndForFd) {
  const fs::path d = temp_dir();
  Result r = run(std::string("sph ") + kEscape + " --times 0.01 --follow 100000 --out " + d.string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--follow: no ion has id 100000"), std::string::npos) << r.output;
  r = run("fd --times 1 --follow 3 --out " + d.string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--follow: fd has no particles"), std::string::npos) << r.output;
  fs::remove_all(d);
}

TEST(FollowIon, LuaFollowReturnsTheHistory) {
  const fs::path d = temp_dir();
  fs::create_directories(d);
  {
    std::ofstream scene(d / "follow.lua");
    scene << "set('ion_c_prime', 0)\nset('sph_cloud_edge', 3)\nset('sph_particles', 600)\n"
             "solver('sph')\nlocal id = follow('outermost')\nadvance_to(0.02)\n"
             "local h = follow_history('h.csv')\n"
             "print('id', id, 'rows', #h, 'first', h[1].state, 'last', h[#h].state)\n"
             "print(pcall(follow, 123456))\n"
             "solver('fd')\nprint(pcall(follow, 3))\n";
  }
  const Result r = run("run " + (d / "follow.lua").string() + " --out " + d.string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("first\tcloud\tlast\tescaped"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("follow: no ion has id 123456"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("ions are followed in the sph solver"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(d / "h.csv"));
  fs::remove_all(d);
}

}  // namespace
