#pragma once
// The ion-escape debugger's memory across frames (display side; the solver is untouched):
// each ion's recent positions by id (trails that survive escapes and re-sorting), the
// escaped ions carried on outward with the velocity they left with until the frame's edge,
// the escape books by side, and the history of one followed ion.
#include <cstdint>
#include <deque>
#include <string>
#include <unordered_map>
#include <vector>

#include "render/frame_data.hpp"
#include "solver/sph/sph_solver.hpp"

namespace adl::app {

// The escapes of a run by side (tilde units), counted from the solver's escape events.
struct EscapeBooks {
  long left = 0, right = 0;             // ions that left at z < 0, z > 0
  double flux_left = 0, flux_right = 0;  // the flux they took (B~ z~)
  long total() const { return left + right; }
};
EscapeBooks escape_books(const std::vector<sph::BaredEvent>& events);

// Where an escaped ion is drawn at t~: from where it left, outward with the speed it left
// with (an inward velocity counts as none).
double ballistic_z(const sph::BaredEvent& e, double t_tilde);

// One sample of the followed ion (tilde units).
struct FollowSample {
  double t_tilde = 0, z = 0, B = 0, vd = 0, h = 0;
  std::string state;  // cloud, boundary, bared, envelope, escaped
};

class IonTracker {
 public:
  explicit IonTracker(size_t trail_length = 6);

  // Follow the ion with this id (-1: none); its history starts afresh.
  void follow(long id);
  long followed() const { return follow_; }
  // Samples the followed ion now (nothing when none is followed or the time has not moved);
  // a change of state is kept as a message.
  void sample(const sph::SphSolver& s);
  const std::vector<FollowSample>& history() const { return history_; }
  // The state changes since the last call, as lines ("ion 17: cloud -> escaped at ...").
  std::vector<std::string> take_messages();
  // The history as CSV (t_tilde, z_tilde, B_tilde, vd_tilde, h_tilde, state), atomically.
  void write_history(const std::string& path) const;

  // The strip's ion row of this state: the ions in the layer and the escaped ones still
  // inside |z~| <= z_frame (ballistic), with ids, flags and trails (for the bared, escaped
  // and followed ions), z scaled by z_scale for the axis. Records the positions (once per
  // time: drawing the same state twice adds nothing).
  render::ParticleRow ion_row(const sph::SphSolver& s, double z_frame, double z_scale);

 private:
  size_t length_;
  double last_t_ = -1;
  std::unordered_map<long, std::deque<double>> trails_;  // z~ per frame, oldest first
  long follow_ = -1;
  std::vector<FollowSample> history_;
  std::vector<std::string> messages_;
};

}  // namespace adl::app
