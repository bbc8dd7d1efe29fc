#pragma once
// Detection of a numerically unstable ambipolar term. The explicit update of the ion drift is
// a diffusion of B (physics.md eq. 4); stepped beyond its limit h^2/(2D) its short modes get an
// amplification factor below -1 per step: B at an ion overshoots, back and forth, by more each
// step, until the field is garbage. A stable step (explicit within its limit, or RKL2) never
// gives a growing step-to-step alternation; the slow breathing of the layer takes many steps
// per period. OscillationWatch follows each ion's B over the steps and reports such growth.
// A step in which an ion around one escaped past the edge (left the sums; an ion frozen into
// the envelope stays in them) is no step of the drift's amplification: B = Phi n jumps with the
// ion number density there. Such a step ends the ion's streak. At a receding edge ions leave
// every other step (N = 2000, alpha0 = 1, eps' x 100, C x 0.1), and the new edge ion's
// field steps up and relaxes back: counted, that alternation looked like a growing
// overshoot, although the run without the watch finishes and converges with the step
// (docs/stability.md). A real blow-up at the edge shows as a collapsing step or
// non-finite values, which stop the run with their own causes.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace adl::sph {

class OscillationWatch {
 public:
  // An ion counts as unstable when its step-to-step change of B has alternated in sign and
  // grown at every step of a streak of at least kStreak steps, by kGrowth in all (from at
  // least kFloor of B), and has reached kMinRelativeChange of B: round-off, tiny wiggles, a
  // one-off jump (a neighbour leaving the edge) and a decaying overshoot never do.
  static constexpr int kStreak = 4;
  static constexpr double kGrowth = 10.0;
  static constexpr double kFloor = 1e-5;
  static constexpr double kMinRelativeChange = 1e-3;
  // cloud ions on each side whose ids must be the same as at the last step (the field's
  // reach: the kernel's support 2h = 2 eta = 4 ion spacings, twice over for margin)
  static constexpr long kReach = 8;

  // After each step: the ions' ids, B and flags (any order; ids < id_limit). Cloud ions only.
  // The ions in the order of z (the solver's sorted arrays).
  void observe(const std::vector<long>& id, const std::vector<double>& B,
               const std::vector<std::uint8_t>& flag);
  bool unstable() const { return unstable_; }
  long ion() const { return worst_id_; }             // the first ion found unstable
  int steps() const { return worst_streak_; }        // the length of its streak
  double growth() const { return worst_growth_; }    // the growth of |dB| over the streak
  double relative_change() const { return worst_change_; }  // its last |dB| / B
  void reset();

 private:
  // per ion of this step: none of the ions within kReach places at the last step escaped
  void mark_unchanged(const std::vector<long>& id, const std::vector<std::uint8_t>& flag);

  std::vector<double> last_B_, last_dB_, streak_start_;  // |dB| where the streak began
  std::vector<int> streak_;
  std::vector<long> order_, last_order_;  // non-boundary ion ids in z order, now and then
  std::vector<long> last_rank_;           // id -> place in last_order_ (-1: none)
  std::vector<std::uint8_t> present_;     // id -> in this step's arrays (0 between calls)
  std::vector<std::uint8_t> unchanged_;   // per ion (index of this step)
  bool unstable_ = false;
  int worst_streak_ = 0;
  long worst_id_ = -1;
  double worst_growth_ = 0.0, worst_change_ = 0.0;
};

}  // namespace adl::sph
