#pragma once
// Pictures of a Run for scenes and the console: frame() PNGs and movies of the main
// solver with its references and its initial state (app/frames.hpp builds the panels).
#include <memory>
#include <string>

#include "app/run.hpp"
#include "render/frame.hpp"
#include "render/frame_data.hpp"
#include "render/output.hpp"

namespace adl {
namespace sph {
class SphSolver;
}

namespace app {

class ParticleTrails;
// The SPH frame: ion values as points over the reference profiles (lines), the particle
// strip (neutrals, ions; boundary particles hollow, bared and envelope ions highlighted with
// trails), the heads-up facts with the live error against the first reference, the log.
render::FrameData sph_frame(const sph::SphSolver& s, const Params& params, const TildeUnits& units,
                            bool physical,
                            const std::vector<std::pair<std::string, Profile>>& references,
                            const Profile& initial, const Diagnostics& first,
                            const std::vector<std::string>& log, ParticleTrails* ion_trails);
// Paper Fig. 3: SPH B(z) at t = 0 and t (points) with the fd solution at both times (lines).
render::FrameData paper_fig3(const Profile& sph0, const Profile& sph1, const Profile& fd0,
                             const Profile& fd1, const Params& params);

class RunPictures {
 public:
  RunPictures();
  ~RunPictures();
  // Each throws std::runtime_error with a clear message (no renderer built, no ffmpeg, ...).
  void set_size(int width, int height);
  void set_physical_units(bool physical) { physical_ = physical; }
  void frame(Run& run, const std::string& path, const std::string& layout);
  void movie_start(const std::string& path, int fps, const std::string& layout);
  void movie_frame(Run& run);
  int movie_stop();  // frames written
  // The paper's figure n (1: initial layer; 2: fd at t~ = 0, 3, 5, 10, 20; 3: sph and fd B(z)
  // at t = 0 and 5.65e4 yr) from the run's
  // parameters, in its own layout and size (as `adlayer figures` draws it).
  void paper_figure(int n, Run& run, const std::string& path);
  bool recording() const;
  // The frame of the run's current state, as frame() and movie_frame() draw it (adlayer
  // view shows it too).
  render::FrameData build(Run& run);

 private:
  render::Renderer& renderer();
  std::unique_ptr<render::Renderer> renderer_;
  std::unique_ptr<render::MovieWriter> movie_;
  render::Layout movie_layout_ = render::Layout::Profiles;
  int width_ = 1280, height_ = 720;
  bool physical_ = false;
  std::unique_ptr<ParticleTrails> trails_;
};

}  // namespace app
}  // namespace adl
