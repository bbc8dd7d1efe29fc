#include "app/pictures/ion_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "solver/io/atomic_file.hpp"

namespace adl::app {

namespace {
const char* state_name(int flag) {
  switch (flag) {
    case 0: return "cloud";
    case 1: return "boundary";
    case 2: return "bared";
    case 3: return "envelope";
    default: return "unknown";
  }
}

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}
}  // namespace

EscapeBooks escape_books(const std::vector<sph::BaredEvent>& events) {
  EscapeBooks b;
  for (const auto& e : events) {
    if (e.z_tilde < 0)
      ++b.left, b.flux_left += e.flux_tilde;
    else
      ++b.right, b.flux_right += e.flux_tilde;
  }
  return b;
}

double ballistic_z(const sph::BaredEvent& e, double t_tilde) {
  const double out = e.z_tilde < 0 ? -1.0 : 1.0;
  const double speed = std::max(0.0, e.v_tilde * out);
  return e.z_tilde + out * speed * std::max(0.0, t_tilde - e.t_tilde);
}

IonTracker::IonTracker(size_t trail_length) : length_(std::max<size_t>(1, trail_length)) {}

void IonTracker::follow(long id) {
  follow_ = id;
  history_.clear();
  messages_.clear();
}

void IonTracker::sample(const sph::SphSolver& s) {
  if (follow_ < 0) return;
  const double t = s.time();
  if (!history_.empty() && (t <= history_.back().t_tilde || history_.back().state == "escaped"))
    return;
  FollowSample now;
  for (const auto& e : s.bared_events())
    if (e.id == follow_) now = {e.t_tilde, e.z_tilde, NAN, NAN, NAN, "escaped"};
  if (now.state.empty()) {
    const sph::ParticleTable ions = s.ion_table();
    for (size_t k = 0; k < ions.id.size(); ++k)
      if (ions.id[k] == follow_)
        now = {t, ions.z[k], ions.B[k], ions.vd[k], ions.h[k], state_name(ions.flag[k])};
  }
  if (now.state.empty()) now = {t, NAN, NAN, NAN, NAN, "unknown"};
  const std::string before = history_.empty() ? "" : history_.back().state;
  if (before != now.state) {
    std::string m = "ion " + std::to_string(follow_) + ": " +
                    (before.empty() ? "followed, " + now.state : before + " -> " + now.state) +
                    " at t~ = " + fmt(now.t_tilde) + ", z~ = " + fmt(now.z);
    if (now.state == "escaped")
      for (const auto& e : s.bared_events())
        if (e.id == follow_) m += ", leaving with v~ = " + fmt(e.v_tilde) + " and flux " + fmt(e.flux_tilde);
    messages_.push_back(m);
  }
  history_.push_back(now);
}

std::vector<std::string> IonTracker::take_messages() {
  std::vector<std::string> m;
  m.swap(messages_);
  return m;
}

void IonTracker::write_history(const std::string& path) const {
  std::string out = "# followed ion " + std::to_string(follow_) +
                    " (tilde units, eq. 15); state: cloud, boundary, bared, envelope, escaped\n"
                    "t_tilde,z_tilde,B_tilde,vd_tilde,h_tilde,state\n";
  char line[256];
  for (const auto& h : history_) {
    std::snprintf(line, sizeof line, "%.9g,%.9g,%.9g,%.9g,%.9g,%s\n", h.t_tilde, h.z, h.B, h.vd,
                  h.h, h.state.c_str());
    out += line;
  }
  io::write_file_atomically(path, out);
}

render::ParticleRow IonTracker::ion_row(const sph::SphSolver& s, double z_frame, double z_scale) {
  const double t = s.time();
  if (t < last_t_) trails_.clear();  // a restored earlier state: the trails start afresh
  const bool record = t != last_t_;
  last_t_ = t;
  const sph::ParticleTable ions = s.ion_table();
  render::ParticleRow row;
  row.label = "ions";
  row.color = render::palette::ion;
  auto add = [&](long id, double z, uint8_t flags) {
    row.z.push_back(z * z_scale);
    row.flags.push_back(flags);
    row.ids.push_back(id);
    row.trails.emplace_back();
    if (id < 0) return;  // boundary ions are made afresh each step: no identity to trail
    if (id == follow_) row.flags.back() |= flags |= render::kParticleFollowed;
    std::deque<double>& trail = trails_[id];
    if (flags & (render::kParticleBared | render::kParticleEscaped | render::kParticleFollowed))
      for (double p : trail) row.trails.back().push_back(p * z_scale);
    if (record) {
      trail.push_back(z);
      if (trail.size() > length_) trail.pop_front();
    }
  };
  for (size_t k = 0; k < ions.z.size(); ++k) {
    uint8_t f = 0;
    if (ions.flag[k] == int(sph::Flag::Boundary)) f |= render::kParticleBoundary;
    if (ions.flag[k] == int(sph::Flag::Bared) || ions.flag[k] == int(sph::Flag::Envelope))
      f |= render::kParticleBared;
    add(ions.id[k], ions.z[k], f);
  }
  for (const auto& e : s.bared_events()) {
    const double z = ballistic_z(e, t);
    if (std::fabs(z) <= z_frame)
      add(e.id, z, render::kParticleEscaped);
    else
      trails_.erase(e.id);  // past the frame's edge: gone from the picture
  }
  return row;
}

}  // namespace adl::app
