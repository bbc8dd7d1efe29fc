#pragma once
// The t~ of a run's animation frames (--frames, --movie): evenly spaced from the run's start
// to its last output time, every frame_dt, or frame_count of them (both ends included), or
// by default RenderOptions::kDefaultMovieSeconds of movie at the movie's fps.
#include <cmath>
#include <string>
#include <vector>

#include "app/pictures/render_options.hpp"

namespace adl::app {

class FrameSchedule {
 public:
  static constexpr long kMaxFrames = 100000;
  FrameSchedule() = default;  // no frames
  // Throws std::invalid_argument when frame_dt would make more than kMaxFrames frames.
  static FrameSchedule from(const RenderOptions& r, double t_start, double t_end);
  long count() const { return count_; }
  // t_start + k dt (a product, not a sum: no drift); a frame_count schedule ends on t_end.
  double time(long k) const;
  double spacing() const { return dt_; }
  // How many frames frame_dt makes from t_start to t_end (kMaxFrames + 1: too many).
  static long count_for(double frame_dt, double t_start, double t_end) {
    const double span = t_end > t_start ? t_end - t_start : 0.0;
    const double n = std::floor(span / frame_dt * (1 + 1e-12)) + 1;  // t_start included
    return n > double(kMaxFrames) ? kMaxFrames + 1 : long(n);
  }

 private:
  double t_start_ = 0, t_end_ = 0, dt_ = 0;
  long count_ = 0;
  bool ends_on_t_end_ = false;
};

// The frame times of a movie M.mp4: M_frames.csv beside it.
std::string frame_times_path(const std::string& movie_path);
// One row per frame, "frame,t_tilde,t_yr", written atomically to `csv_path`.
void write_frame_times(const std::string& csv_path, const std::vector<double>& t_tilde,
                       double yr_per_tilde);

}  // namespace adl::app
