// SPH snapshots: an HDF5 round trip and a bit-identical continuation; mid-run changes.
#include <gtest/gtest.h>

#include <filesystem>

#include "solver/io/snapshot_h5.hpp"
#include "solver/sph/sph_solver.hpp"

using namespace adl;

namespace {
Params small() {
  Params p;
  p.set("sph_particles", 200.0);
  return p;
}
}  // namespace

TEST(SphSnapshot, RestartThroughHdf5IsBitIdentical) {
  const Params p = small();
  sph::SphSolver straight(p), first(p);
  straight.advance_to(0.02);
  straight.advance_to(0.05);
  first.advance_to(0.02);
  const std::string path = (std::filesystem::temp_directory_path() / "adlayer_sph_snap.h5").string();
  io::write_snapshot(path, {first.snapshot(), p, "", "test", {}});
  const io::Snapshot back = io::read_snapshot(path);
  sph::SphSolver resumed(back.params);
  resumed.restore(back.state);
  EXPECT_EQ(resumed.time(), first.time());
  resumed.advance_to(0.05);
  ASSERT_EQ(straight.ions().z.size(), resumed.ions().z.size());
  EXPECT_EQ(straight.ions().z, resumed.ions().z);
  EXPECT_EQ(straight.ions().B, resumed.ions().B);
  EXPECT_EQ(straight.neutrals().z, resumed.neutrals().z);
  EXPECT_EQ(straight.neutrals().v, resumed.neutrals().v);
  EXPECT_EQ(straight.steps(), resumed.steps());
  std::filesystem::remove(path);
}

TEST(SphSnapshot, OtherParticleNumberIsRefused) {
  sph::SphSolver a(small());
  Params q = small();
  q.set("sph_particles", 240.0);
  sph::SphSolver b(q);
  EXPECT_THROW(b.restore(a.snapshot()), std::runtime_error);
}

TEST(SphMidRun, LowerDragCoefficientDrainsTheFieldFaster) {
  // gamma_AD halved at t1: identical to the unchanged run up to t1, and afterwards the
  // ambipolar diffusion (rate ~ 1/gamma_AD) drains the central field faster.
  const Params p = small();
  sph::SphSolver same(p), changed(p);
  const double t1 = 0.03, t2 = 0.1;
  same.advance_to(t1);
  changed.advance_to(t1);
  EXPECT_EQ(same.central_field(), changed.central_field());
  Params q = p;
  q.set("gamma_ad", p.real("gamma_ad") / 2);
  changed.update_parameters(q, {"gamma_ad"});
  same.advance_to(t2);
  changed.advance_to(t2);
  const double B0 = sph::SphSolver(p).central_field();
  const double loss_same = B0 - same.central_field(), loss_changed = B0 - changed.central_field();
  std::printf("central B loss by t~ = %g: %.4e unchanged, %.4e with gamma_AD halved at t~ = %g\n", t2,
              loss_same, loss_changed, t1);
  EXPECT_GT(loss_changed, loss_same * 1.2);
}

TEST(SphMidRun, GravitySwitchedOffTheLayerExpands) {
  // Without self-gravity (eq. 25) nothing holds the layer: pressure and field push it apart,
  // so the central density falls; with gravity it stays within 1% over the same time.
  const Params p = small();
  sph::SphSolver held(p), released(p);
  const double rho0 = held.central_density();
  Params q = p;
  q.set("sph_gravity", 0.0);
  released.update_parameters(q, {"sph_gravity"});
  held.advance_to(0.05);
  released.advance_to(0.05);
  EXPECT_NEAR(held.central_density() / rho0, 1.0, 0.01);
  EXPECT_LT(released.central_density() / rho0, 0.97);
}
