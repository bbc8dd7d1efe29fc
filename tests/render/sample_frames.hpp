#pragma once
// Frames with known content for the renderer tests.
#include <cmath>

#include "render/frame_data.hpp"

namespace adl::render::testing {

// Three panels (B, rho on a log axis, v_d) of analytic curves, a particle strip with
// n_particles (half ions, half neutrals; some boundary, bared and escaped) and the HUD.
inline FrameData sample_frame(size_t n_particles = 1000, double shift = 0.0) {
  FrameData f;
  f.title = "sample   t̃ = 1.25";
  const int n = 512;
  Series B{"reference (fd)", SeriesStyle::Line, palette::blue, 2.0f, {}, {}, {}};
  Series Bp{"SPH ions", SeriesStyle::Points, palette::vermillion, 2.5f, {}, {}, {}};
  Series rho{"ρ̃", SeriesStyle::Line, palette::green, 2.0f, {}, {}, {}};
  Series rho2{"Spitzer", SeriesStyle::Dashed, palette::black, 1.5f, {}, {}, {}};
  Series vd{"v_d", SeriesStyle::Line, palette::purple, 2.0f, {}, {}, {}};
  for (int i = 0; i < n; ++i) {
    const double z = -8.0 + 16.0 * i / (n - 1) + shift;
    const double c = std::cosh(z / 2);
    B.x.push_back(z), B.y.push_back(std::sqrt(0.5) / c);
    rho.x.push_back(z), rho.y.push_back(0.5 / (c * c));
    rho2.x.push_back(z), rho2.y.push_back(1 / (std::cosh(z) * std::cosh(z)));
    vd.x.push_back(z), vd.y.push_back(std::sqrt(2.0) * std::sinh(z / 2) / (1 + 1e-3 * c * c * c * c * c));
    if (i % 8 == 0) {
      Bp.x.push_back(z), Bp.y.push_back(std::sqrt(0.5) / c * (1 + 0.02 * std::sin(3 * z)));
      Bp.flags.push_back(std::fabs(z) > 7 ? kPointHighlight : 0);
    }
  }
  Panel pb;
  pb.title = "magnetic field";
  pb.x.title = "z̃";
  pb.y.title = "B̃";
  pb.x.min = -8, pb.x.max = 8;
  pb.shaded = {{-8, -4.5}, {4.5, 8}};
  pb.shaded_label = "out of cloud";
  pb.series = {B, Bp};
  pb.notes = {"L_1 = 2.31×10^{-3}", "L_∞ = 8.4×10^{-3}"};
  Panel pr;
  pr.title = "neutral density";
  pr.x.title = "z̃";
  pr.y.title = "ρ̃";
  pr.y.log = true;
  pr.x.min = -8, pr.x.max = 8;
  pr.legend = Corner::BottomRight;
  pr.shaded = pb.shaded;
  pr.series = {rho, rho2};
  Panel pv;
  pv.title = "drift velocity";
  pv.x.title = "z̃";
  pv.y.title = "ṽ_d";
  pv.x.min = -8, pv.x.max = 8;
  pv.legend = Corner::TopLeft;
  pv.shaded = pb.shaded;
  pv.series = {vd};
  f.panels = {pb, pr, pv};

  ParticleRow ions{"ions", palette::vermillion, {}, {}, {}};
  ParticleRow neutrals{"neutrals", palette::blue, {}, {}, {}};
  const size_t half = n_particles / 2;
  for (size_t i = 0; i < half; ++i) {
    // Equal-mass spacing of the layer: z = 2 artanh(s).
    const double s = -0.999 + 1.998 * (i + 0.5) / half;
    const double z = 2 * std::atanh(s) + shift;
    const bool boundary = std::fabs(z) > 7;
    neutrals.z.push_back(z);
    neutrals.flags.push_back(boundary ? kParticleBoundary : 0);
    ions.z.push_back(z * 1.01);
    uint8_t flag = boundary ? kParticleBoundary : 0;
    std::vector<double> trail;
    if (i == 3 || i == half - 4) {
      flag = kParticleEscaped;
      for (int k = 4; k >= 1; --k) trail.push_back(z * 1.01 - 0.15 * k * (z > 0 ? 1 : -1));
    } else if (i == 20 || i == half - 21) {
      flag = kParticleBared;
      for (int k = 3; k >= 1; --k) trail.push_back(z * 1.01 - 0.1 * k * (z > 0 ? 1 : -1));
    }
    ions.flags.push_back(flag);
    ions.trails.push_back(trail);
  }
  f.particles.title = "particles";
  f.particles.x.title = "z̃";
  f.particles.x.min = -8, f.particles.x.max = 8;
  f.particles.shaded = pb.shaded;
  f.particles.rows = {ions, neutrals};
  f.hud = {{"t̃", "1.25  (6.72e4 yr)"}, {"step", "12408"}, {"Δt̃", "3.1e-5  (diffusion)"},
           {"ions in cloud", "496 / 500"}, {"bared / escaped", "2 / 2"},
           {"mass drift", "0"}, {"flux drift", "-1.2e-9"}, {"L1(B) vs fd", "2.31e-3"},
           {"alpha0", "1 (changed)"}};
  f.log = {"adlayer sph --set alpha0=1", "t~ = 1.0: wrote frame_00010.png", "t~ = 1.25: 2 ions escaped"};
  return f;
}

}  // namespace adl::render::testing
