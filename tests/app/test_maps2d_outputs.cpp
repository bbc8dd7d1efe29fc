// The 2D layer's maps from the command line and from a scene (docs/maps2d.md): adlayer sph2d
// --map/--overlay/--arrows/--frames/--movie and a Lua scene's frame() and movie of
// solver("sph2d") write map PNGs (and a movie with the frames asked for); bad map options
// are refused naming what is allowed.
#include <gtest/gtest.h>

#include <stb_image.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "tests/run_binary.hpp"

namespace {
namespace fs = std::filesystem;
using adl::testing::run_adlayer;
using adl::testing::run_command;

const std::string kSmall = "--set sph2d_particles=1024 --set sph2d_relax=0.2 "
                           "--set sph2d_perturbation=noise --set sph2d_amplitude=0.05 ";

// The PNG's width and height (false when it cannot be read).
bool png_size(const fs::path& p, int& w, int& h) {
  int channels = 0;
  unsigned char* px = stbi_load(p.c_str(), &w, &h, &channels, 3);
  if (!px) return false;
  stbi_image_free(px);
  return true;
}

TEST(Maps2dOutputs, CommandWritesAMapPerOutputTimeAndAMovie) {
  const fs::path dir = adl::testing::unique_temp_dir("maps2d_cmd");
  const bool ffmpeg = run_command("command -v ffmpeg").code == 0;
  const auto r = run_adlayer("sph2d " + kSmall + "--times 0.05,0.1 --out " + dir.string() +
                             " --frames " + (dir / "f").string() + " --map B --overlay ions "
                             "--arrows drift --size 640x360 --quiet" +
                             (ffmpeg ? " --movie " + (dir / "m.mp4").string() + " --movie-frames 4" : ""));
  ASSERT_EQ(r.code, 0) << r.output;
  int w = 0, h = 0;
  for (const char* t : {"0.05", "0.1"}) {
    ASSERT_TRUE(png_size(dir / "f" / (std::string("sph2d_B_t") + t + ".png"), w, h)) << t;
    EXPECT_EQ(w, 640);
    EXPECT_EQ(h, 360);
  }
  if (ffmpeg) {
    EXPECT_NE(r.output.find("wrote 4 movie frames"), std::string::npos) << r.output;
    EXPECT_TRUE(fs::exists(dir / "m.mp4"));
  }
}

TEST(Maps2dOutputs, BadMapOptionsAreRefusedNamingTheAllowedOnes) {
  const fs::path dir = adl::testing::unique_temp_dir("maps2d_bad");
  auto r = run_adlayer("sph2d --times 0.1 --out " + dir.string() + " --map T");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("density"), std::string::npos) << r.output;
  r = run_adlayer("sph2d --times 0.1 --out " + dir.string() + " --colormap jet");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("viridis"), std::string::npos) << r.output;
  r = run_adlayer("sph2d --times 0.1 --out " + dir.string() + " --map-range 1,0");
  EXPECT_EQ(r.code, 2) << r.output;
}

TEST(Maps2dOutputs, SceneFramesAndMoviesOfTheLayerAreMaps) {
  const fs::path dir = adl::testing::unique_temp_dir("maps2d_scene");
  fs::create_directories(dir);
  const bool ffmpeg = run_command("command -v ffmpeg").code == 0;
  std::ofstream(dir / "scene.lua")
      << "set('sph2d_particles', 1024)\nset('sph2d_relax', 0.2)\nsolver('sph2d')\n"
         "frame_size(480, 270)\n"
      << (ffmpeg ? "movie_start('m.mp4', 10, 'map:density:none:velocity', 0.05)\n" : "")
      << "advance_to(0.1)\n" << (ffmpeg ? "print('frames', movie_stop())\n" : "")
      << "frame('b.png', 'map:B:particles:drift:viridis')\n"
         "print(pcall(frame, 'x.png', 'map:T'))\n";
  const auto r = run_adlayer("run " + (dir / "scene.lua").string() + " --out " + dir.string());
  ASSERT_EQ(r.code, 0) << r.output;
  int w = 0, h = 0;
  ASSERT_TRUE(png_size(dir / "b.png", w, h));
  EXPECT_EQ(w, 480);
  EXPECT_EQ(h, 270);
  EXPECT_NE(r.output.find("false"), std::string::npos) << r.output;  // map:T refused
  EXPECT_NE(r.output.find("ion_fraction"), std::string::npos) << r.output;
  if (ffmpeg) EXPECT_NE(r.output.find("frames\t3"), std::string::npos) << r.output;  // t~ = 0, 0.05, 0.1
}

}  // namespace
