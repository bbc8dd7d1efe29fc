#include "solver/sph/stability.hpp"

#include <algorithm>
#include <cmath>

#include "solver/sph/particles.hpp"

namespace adl::sph {

void OscillationWatch::reset() {
  last_B_.clear();
  last_dB_.clear();
  streak_start_.clear();
  streak_.clear();
  unstable_ = false;
  worst_streak_ = 0;
  worst_id_ = -1;
  worst_growth_ = worst_change_ = 0.0;
}

void OscillationWatch::observe(const std::vector<long>& id, const std::vector<double>& B,
                               const std::vector<std::uint8_t>& flag) {
  long max_id = -1;
  for (size_t k = 0; k < id.size(); ++k)
    if (is_cloud(flag[k]) && id[k] > max_id) max_id = id[k];
  if (size_t(max_id + 1) > last_B_.size()) {  // first call (or more ids): sized once
    last_B_.resize(size_t(max_id + 1), std::nan(""));
    last_dB_.resize(size_t(max_id + 1), 0.0);
    streak_start_.resize(size_t(max_id + 1), 0.0);
    streak_.resize(size_t(max_id + 1), 0);
  }
  for (size_t k = 0; k < id.size(); ++k) {
    if (!is_cloud(flag[k]) || id[k] < 0) continue;
    const size_t j = size_t(id[k]);
    const double dB = B[k] - last_B_[j];
    if (std::isfinite(dB)) {
      int& s = streak_[j];
      if (dB * last_dB_[j] < 0.0 && std::abs(dB) > std::abs(last_dB_[j])) {
        if (s == 0) streak_start_[j] = std::max(std::abs(last_dB_[j]), kFloor * std::abs(B[k]));
        ++s;
      } else {
        s = 0;
      }
      const double growth = s > 0 ? std::abs(dB) / streak_start_[j] : 0.0;
      const double change = std::abs(dB) / std::abs(B[k]);
      if (!unstable_ && s >= kStreak && growth >= kGrowth && change >= kMinRelativeChange) {
        unstable_ = true;
        worst_id_ = id[k];
        worst_streak_ = s;
        worst_growth_ = growth;
        worst_change_ = change;
      }
      last_dB_[j] = dB;
    }
    last_B_[j] = B[k];
  }
}

}  // namespace adl::sph
