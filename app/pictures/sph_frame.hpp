#pragma once
// The frame of the two-fluid SPH: ion values (B, v_d) and the neutrals' density as points
// over the reference profiles, the particle strip (escaped ions carried on outward, trails,
// escape counters by side, the followed ion), the escape history, the heads-up facts.
#include <string>
#include <utility>
#include <vector>

#include "app/pictures/ion_tracker.hpp"
#include "render/frame_data.hpp"
#include "solver/core/params.hpp"
#include "solver/core/solver.hpp"

namespace adl {
namespace sph {
class SphSolver;
}

namespace app {

// Panels of the escape history (when edge ions escape, sph_edge_ions = escape): ions escaped
// and the flux they took against t~, each side; the followed ion's escape highlighted.
std::vector<render::Panel> escape_history_panels(const std::vector<sph::BaredEvent>& events,
                                                 double t_now, double flux_total, long followed);

// The SPH frame. tracker: the trails, the escaped ions' flight and the followed ion (null:
// no trails, nothing followed).
render::FrameData sph_frame(const sph::SphSolver& s, const Params& params, const TildeUnits& units,
                            bool physical,
                            const std::vector<std::pair<std::string, Profile>>& references,
                            const Profile& initial, const Diagnostics& first,
                            const std::vector<std::string>& log, IonTracker* tracker);

}  // namespace app
}  // namespace adl
