// splash (Debian `splash`, the SPH visualiser) opens what adlayer sph writes (docs/splash.md):
// it reads DIR/splash/sph_<index>.csv with its own csv reader, finds the coordinate, h, mass,
// density and particle type from the header, takes the time from the first line, and draws a
// PNG headless (-dev /png) that is not blank. Skipped where splash is not installed.
#include <gtest/gtest.h>

#include <stb_image.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "tests/run_binary.hpp"

namespace {
namespace fs = std::filesystem;

// Pixels that differ from the top-left (background) pixel.
long drawn_pixels(const fs::path& png, int& w, int& h) {
  int channels = 0;
  unsigned char* px = stbi_load(png.c_str(), &w, &h, &channels, 3);
  if (!px) return -1;
  long n = 0;
  for (long k = 0; k < long(w) * h; ++k)
    n += px[3 * k] != px[0] || px[3 * k + 1] != px[1] || px[3 * k + 2] != px[2];
  stbi_image_free(px);
  return n;
}

bool have_splash() { return adl::testing::run_command("command -v splash").code == 0; }

}  // namespace

TEST(FilesSplash, SplashReadsTheParticlesAndDrawsThem) {
  if (!have_splash()) GTEST_SKIP() << "splash not installed (Debian package splash)";
  const fs::path dir = adl::testing::unique_temp_dir("files_splash");
  const auto r = adl::testing::run_adlayer("sph --set sph_particles=200 --times 0.2,1 --out " + dir.string());
  ASSERT_EQ(r.code, 0) << r.output;
  const fs::path sp = dir / "splash";
  ASSERT_TRUE(fs::exists(sp / "sph_0000.csv") && fs::exists(sp / "sph_0001.csv"));
  ASSERT_TRUE(fs::exists(sp / "splash.defaults"));
  // x against B (column 6), both output times, headless
  const auto s = adl::testing::run_command("cd " + sp.string() +
                                           " && timeout 120 splash -x 1 -y 6 -dev /png sph_0000.csv sph_0001.csv");
  ASSERT_EQ(s.code, 0) << s.output;
  // what splash understood of the files
  EXPECT_NE(s.output.find("setting time =    1.0000"), std::string::npos) << s.output;
  EXPECT_NE(s.output.find("Assuming 1 dimensions, coords in cols  1 to  1"), std::string::npos) << s.output;
  EXPECT_NE(s.output.find("Assuming density in column  5, mass in  4, h in  3"), std::string::npos) << s.output;
  EXPECT_NE(s.output.find("Assuming particle type in column  9"), std::string::npos) << s.output;
  EXPECT_NE(s.output.find("n() =  100, n(type 2) =  "), std::string::npos) << s.output;
  // splash.defaults draws the ions too: the range of itype it plots is 1 to 2
  const auto t = adl::testing::run_command("cd " + sp.string() + " && timeout 120 splash -x 1 -y 9 -dev /png sph_0001.csv");
  EXPECT_NE(t.output.find("itype min, max =   1.0000        2.0000"), std::string::npos) << t.output;
  for (const char* png : {"splash_0000.png", "splash_0001.png"}) {
    int w = 0, h = 0;
    const long drawn = drawn_pixels(sp / png, w, h);
    ASSERT_GT(w, 100) << png;
    // axes, labels and a curve of 200 particles: well over a thousand pixels, and no more
    // than a fifth of the picture (a picture all one colour but the corner would fail too)
    EXPECT_GT(drawn, 1000) << png;
    EXPECT_LT(drawn, long(w) * h / 5) << png;
  }
  fs::remove_all(dir);
}
