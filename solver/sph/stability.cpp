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
  order_.clear();
  last_order_.clear();
  last_rank_.clear();
  present_.clear();
  unstable_ = false;
  worst_streak_ = 0;
  worst_id_ = -1;
  worst_growth_ = worst_change_ = 0.0;
}

// Did an ion within kReach places of each ion at the last step escape (leave the arrays)?
// Every ion in the neighbour sums counts but the boundary ions (rebuilt at every
// evaluation): cloud, bared and frozen envelope ions; ions changing places do not count.
void OscillationWatch::mark_unchanged(const std::vector<long>& id,
                                      const std::vector<std::uint8_t>& flag) {
  const auto counts = [&](size_t k) {
    return id[k] >= 0 && flag[k] != std::uint8_t(Flag::Boundary);
  };
  long max_id = -1;
  for (size_t k = 0; k < id.size(); ++k)
    if (counts(k)) max_id = std::max(max_id, id[k]);
  for (long v : last_order_) max_id = std::max(max_id, v);
  if (size_t(max_id + 1) > last_rank_.size()) last_rank_.resize(size_t(max_id + 1), -1);
  if (size_t(max_id + 1) > present_.size()) present_.resize(size_t(max_id + 1), 0);
  order_.clear();
  for (size_t k = 0; k < id.size(); ++k)
    if (counts(k)) order_.push_back(id[k]), present_[size_t(id[k])] = 1;
  const long n_last = long(last_order_.size());
  unchanged_.assign(id.size(), 0);
  for (size_t k = 0; k < id.size(); ++k) {
    if (!counts(k)) continue;
    const long r0 = last_rank_[size_t(id[k])];
    bool same = r0 >= 0;
    for (long d = -kReach; d <= kReach && same; ++d)
      if (r0 + d >= 0 && r0 + d < n_last) same = present_[size_t(last_order_[size_t(r0 + d)])];
    unchanged_[k] = same ? 1 : 0;
  }
  for (long v : last_order_) last_rank_[size_t(v)] = -1;
  for (long v : order_) present_[size_t(v)] = 0;
  for (size_t q = 0; q < order_.size(); ++q) last_rank_[size_t(order_[q])] = long(q);
  last_order_.swap(order_);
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
  mark_unchanged(id, flag);
  for (size_t k = 0; k < id.size(); ++k) {
    if (!is_cloud(flag[k]) || id[k] < 0) continue;
    const size_t j = size_t(id[k]);
    const double dB = B[k] - last_B_[j];
    if (!unchanged_[k]) {  // the ions around it changed: no step of the drift alone
      streak_[j] = 0;
      last_dB_[j] = 0.0;
    } else if (std::isfinite(dB)) {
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
