// Every shipped scene (scenes/*.lua) runs headless at a reduced size and exits 0.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "solver/core/params.hpp"
#include "tests/run_binary.hpp"

namespace fs = std::filesystem;

namespace {
std::vector<std::string> scene_files() {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(fs::path(ADL_SOURCE_DIR) / "scenes"))
    if (e.path().extension() == ".lua") out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

// Reduced sizes for the suite: small grids and particle numbers, wherever the table has them.
std::string reduced_size() {
  std::string sets;
  const std::pair<const char*, const char*> small[] = {
      {"fd_points", "300"}, {"grid_points", "300"}, {"sph_particles", "200"},
      {"sph2d_particles", "2048"}};
  for (const auto& [name, value] : small)
    if (adl::find_param(name)) sets += std::string(" --set ") + name + "=" + value;
  return sets;
}
}  // namespace

class ShippedScene : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedScene, RunsHeadlessAtReducedSize) {
  const fs::path out = adl::testing::unique_temp_dir("scene_out");
  const adl::testing::CommandResult r = adl::testing::run_adlayer(
      std::string("run ") + ADL_SOURCE_DIR + "/scenes/" + GetParam() + reduced_size() +
      " --quiet --out " + out.string());
  ASSERT_NE(r.code, -1) << r.output;
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_FALSE(fs::is_empty(out)) << "the scene wrote nothing\n" << r.output;
}

INSTANTIATE_TEST_SUITE_P(Scenes, ShippedScene, ::testing::ValuesIn(scene_files()),
                         [](const auto& info) {
                           std::string n = info.param.substr(0, info.param.size() - 4);
                           for (char& c : n)
                             if (!isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });
