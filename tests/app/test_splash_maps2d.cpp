// splash (Debian `splash`) and adlayer interpolate the same 2D layer onto the same pixels
// (docs/maps2d.md "splash agreement"): one sph2d snapshot written for splash
// (solver/sph2d/splash2d.hpp), splash's own pixel array (-o ascii) of the neutral density and
// of B~ against adlayer's exact splat on the same grid. Skipped without splash.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "solver/core/params.hpp"
#include "solver/sph2d/layer_maps.hpp"
#include "solver/sph2d/splash2d.hpp"
#include "solver/sph2d/sph2d_solver.hpp"
#include "tests/run_binary.hpp"

namespace {
namespace fs = std::filesystem;
using namespace adl;

// splash's "-o ascii" pixel map: a header of '#' lines, the last "# nx ny", then rows j = 1
// (the bottom, y = ymin) to ny of nx values.
struct Pix {
  int nx = 0, ny = 0;
  std::vector<double> v;  // row-major from the bottom row
};
Pix read_pix(const fs::path& p) {
  std::ifstream in(p);
  Pix pix;
  std::string line, last_header;
  while (in.peek() == '#' && std::getline(in, line)) last_header = line;
  std::istringstream(last_header.substr(1)) >> pix.nx >> pix.ny;
  double x;
  while (in >> x) pix.v.push_back(x);
  return pix;
}

bool have_splash() { return adl::testing::run_command("command -v splash").code == 0; }

struct Agreement {
  double max_relative, l1_relative;  // max |a - s| / max s, sum |a - s| / sum s
};

Agreement compare(const std::vector<double>& ours, const Pix& theirs, int nx, int nz) {
  double peak = 0, diff_max = 0, diff_sum = 0, sum = 0;
  for (int r = 0; r < nz; ++r)
    for (int i = 0; i < nx; ++i) {
      const double a = ours[size_t(r) * nx + i];
      const double s = theirs.v[size_t(nz - 1 - r) * nx + i];  // splash's rows from the bottom
      peak = std::max(peak, s);
      diff_max = std::max(diff_max, std::abs(a - s));
      diff_sum += std::abs(a - s);
      sum += s;
    }
  return {diff_max / peak, diff_sum / sum};
}

// The fragmenting layer at t~ = 0.3 (4096 particles, seeded noise): splash's interpolation
// and adlayer's splat of the neutral density and of B~ agree to 1 % of the peak pixel
// (splash samples kernels wider than 5 pixels at the pixel centre where adlayer integrates
// over the pixel, and writes 7 digits), 0.2 % in the L1 norm; measured 2e-3 and 3e-4.
TEST(SplashMaps2d, SplashAndAdlayerInterpolateTheSameMap) {
  if (!have_splash()) GTEST_SKIP() << "splash not installed (Debian package splash)";
  Params p;
  p.set("sph2d_particles", 4096.0);
  p.set("sph2d_perturbation", "noise");
  p.set("sph2d_amplitude", 0.05);
  p.set("sph2d_relax", 0.5);
  sph2d::Sph2dSolver s(p);
  s.advance_to(0.3);
  const fs::path dir = adl::testing::unique_temp_dir("splash_maps2d");
  fs::create_directories(dir);
  const double lx = s.config().lx, z_half = sph2d::layer_map_half_height(s.config());
  const int nx = 384, nz = int(std::lround(nx * 2 * z_half / lx));  // square pixels, as splash's
  ASSERT_NEAR(nz * lx / nx, 2 * z_half, 1e-9) << "the grid must hold whole square pixels";
  sph2d::write_splash_layer(dir.string(), "layer_", s.neutrals(), s.ions(), lx, s.time());
  sph2d::write_splash_map_settings(dir.string(), lx, z_half, nx, true);
  const sph2d::LayerMapInput in{&s.neutrals(), &s.ions(), s.config().tau, 1.0, 1};
  const sph2d::PixelGrid g = sph2d::layer_pixel_grid(lx, z_half, nx, nz);
  for (const auto& [file, q] : {std::pair{"layer_neutrals.csv", sph2d::MapQuantity::Density},
                                std::pair{"layer_ions.csv", sph2d::MapQuantity::Field}}) {
    const auto r = adl::testing::run_command("cd " + dir.string() + " && timeout 120 splash -r 5 "
                                             "-dev /png -o ascii " + file);
    ASSERT_EQ(r.code, 0) << r.output;
    EXPECT_NE(r.output.find("Assuming 2 dimensions, coords in cols  1 to  2"), std::string::npos) << r.output;
    const Pix pix = read_pix(dir / (std::string(file) + "_rho_proj.pix"));
    ASSERT_EQ(pix.nx, nx) << r.output;
    ASSERT_EQ(pix.ny, nz) << r.output;
    ASSERT_EQ(pix.v.size(), size_t(nx) * nz);
    const Agreement a = compare(sph2d::layer_map(in, q, g), pix, nx, nz);
    EXPECT_LT(a.max_relative, 1e-2) << file;
    EXPECT_LT(a.l1_relative, 2e-3) << file;
    std::printf("%s: max |adlayer - splash| / peak = %.3g, L1 relative %.3g\n", file,
                a.max_relative, a.l1_relative);
  }
}

}  // namespace
