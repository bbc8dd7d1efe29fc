#include "app/pictures/frame_schedule.hpp"

#include <cmath>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <string>

#include "solver/io/atomic_file.hpp"

namespace adl::app {

FrameSchedule FrameSchedule::from(const RenderOptions& r, double t_start, double t_end) {
  FrameSchedule s;
  if (!r.animated()) return s;
  s.t_start_ = t_start, s.t_end_ = t_end;
  if (r.frame_dt > 0) {
    s.count_ = count_for(r.frame_dt, t_start, t_end);
    if (s.count_ > kMaxFrames)
      throw std::invalid_argument("--frame-dt: " + std::to_string(r.frame_dt) + " makes more than " +
                                  std::to_string(kMaxFrames) + " frames; give a larger interval");
    s.dt_ = r.frame_dt;
    return s;
  }
  s.count_ = r.frame_count > 0 ? r.frame_count
                               : std::max(2L, std::lround(RenderOptions::kDefaultMovieSeconds * r.fps));
  if (!(t_end > t_start)) s.count_ = 1;  // nothing to animate: the one state
  s.dt_ = s.count_ > 1 ? (t_end - t_start) / double(s.count_ - 1) : 0.0;
  s.ends_on_t_end_ = true;
  return s;
}

double FrameSchedule::time(long k) const {
  if (ends_on_t_end_ && k == count_ - 1) return t_end_;
  return t_start_ + double(k) * dt_;
}

std::string frame_times_path(const std::string& movie_path) {
  const std::filesystem::path p(movie_path);
  return (p.parent_path() / (p.stem().string() + "_frames.csv")).string();
}

void write_frame_times(const std::string& path, const std::vector<double>& t_tilde,
                       double yr_per_tilde) {
  std::ostringstream f;
  f.precision(10);
  f << "frame,t_tilde,t_yr\n";
  for (size_t k = 0; k < t_tilde.size(); ++k)
    f << k << ',' << t_tilde[k] << ',' << t_tilde[k] * yr_per_tilde << '\n';
  io::write_file_atomically(path, f.str());
}

}  // namespace adl::app
