#pragma once
// The frame of the two-fluid SPH: ion values as points over the reference profiles, the
// particle strip (with trails of the bared and escaped ions), the heads-up facts.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "render/frame_data.hpp"
#include "solver/core/params.hpp"
#include "solver/core/solver.hpp"

namespace adl {
namespace sph {
class SphSolver;
}

namespace app {

// Short trails for a row of the particle strip: remembers the last positions of every
// particle (same order each frame) and hands them to the flagged ones (by default bared
// and escaped ions), so their escape can be watched.
class ParticleTrails {
 public:
  explicit ParticleTrails(size_t length = 8,
                          uint8_t flagged = render::kParticleBared | render::kParticleEscaped);
  // Records row.z and sets row.trails: earlier positions, oldest first, for flagged
  // particles; empty for the others. A change in the particle count starts afresh.
  void update(render::ParticleRow& row);

 private:
  size_t length_;
  uint8_t flagged_;
  std::vector<std::vector<double>> history_;  // per particle, oldest first
};

// The SPH frame: ion values as points over the reference profiles (lines), the particle
// strip (neutrals, ions; boundary particles hollow, bared and envelope ions highlighted with
// trails), the heads-up facts with the live error against the first reference, the log.
render::FrameData sph_frame(const sph::SphSolver& s, const Params& params, const TildeUnits& units,
                            bool physical,
                            const std::vector<std::pair<std::string, Profile>>& references,
                            const Profile& initial, const Diagnostics& first,
                            const std::vector<std::string>& log, ParticleTrails* ion_trails);

}  // namespace app
}  // namespace adl
