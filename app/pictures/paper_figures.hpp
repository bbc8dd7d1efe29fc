#pragma once
// The paper's figures drawn from adlayer's solvers, each in its own layout and default
// pixel size: Fig. 1 the initial layer, Fig. 2 the quasi-static fd solution at
// t~ = 0, 3, 5, 10, 20, Fig. 3 the two-fluid SPH against fd at t = 0 and 5.65e4 yr.
// The callers run the solvers (`adlayer figures`, the Lua paper_figure()).
#include <vector>

#include "render/frame.hpp"
#include "render/frame_data.hpp"
#include "solver/core/params.hpp"
#include "solver/core/solver.hpp"

namespace adl::app {

struct FigureFormat {
  render::Layout layout;
  int width, height;  // pixels
};
constexpr FigureFormat kFig1Format{render::Layout::PaperFig1, 1100, 960};
constexpr FigureFormat kFig2Format{render::Layout::PaperFig2, 1400, 700};
constexpr FigureFormat kFig3Format{render::Layout::PaperFig3, 1100, 700};

// Paper Fig. 1: the initial neutral density, ion density and drift velocity, cloud and
// out-of-cloud medium (shaded beyond 4.5 z_inf), in AU, kg/m^3 and km/s.
render::FrameData paper_fig1(const Params& params);
// Paper Fig. 2: (a) v~_d and (b) rho~ against z~ at the given times (tilde units).
render::FrameData paper_fig2(const std::vector<Profile>& profiles);
// The times of the paper's Fig. 2 (t~).
const std::vector<double>& paper_fig2_times();
// Paper Fig. 3: SPH B(z) at t = 0 and t (points) with the fd solution at both times (lines).
render::FrameData paper_fig3(const Profile& sph0, const Profile& sph1, const Profile& fd0,
                             const Profile& fd1, const Params& params);

}  // namespace adl::app
