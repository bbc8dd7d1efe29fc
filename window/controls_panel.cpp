#include "window/controls_panel.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace adl::window {

ControlsPanel::ControlsPanel(int width, int height, int x_offset, bool print_controls,
                             PanelActions actions)
    : width_(width),
      height_(height),
      x_offset_(x_offset),
      print_controls_(print_controls),
      actions_(std::move(actions)) {}

// Time, play, speed and the outputs.
void ControlsPanel::time_controls(const PanelState& state) {
  const TildeUnits clock = state.run.clock_units();
  const double t = state.run.time();
  if (state.physical) ImGui::Text("%s  (t~ = %.4g)", shown_time(t, clock, true).c_str(), t);
  else ImGui::Text("%s  (%.3g yr)", shown_time(t, clock, false).c_str(), t * clock.time / si::yr);
  ImGui::Text("%.0f frames/s%s", state.frames_per_second, state.held ? "   held" : "");
  if (ImGui::Button(state.playing ? "Pause" : "Play")) actions_.toggle_play();
  report_control("play");
  ImGui::SameLine();
  if (ImGui::Button("Step")) actions_.step();
  report_control("step");
  ImGui::SameLine();
  if (ImGui::Button("Restart")) actions_.restart();
  report_control("restart");
  float speed = float(state.speed);
  if (ImGui::SliderFloat("t~ per s", &speed, 0.01f, 100.0f, "%.3g", ImGuiSliderFlags_Logarithmic))
    actions_.set_speed(speed);
  if (state.physical) ImGui::Text("  = %.3g yr of the layer per second", state.speed * clock.time / si::yr);
  if (ImGui::Button("PNG")) actions_.png();
  report_control("png");
  ImGui::SameLine();
  if (ImGui::Button("Snapshot")) actions_.snapshot();
  report_control("snapshot");
  ImGui::SameLine();
  if (ImGui::Button(state.recording ? "Stop movie" : "Record movie")) actions_.toggle_movie();
  report_control("movie");
  bool physical = state.physical, large = state.large_text;
  if (ImGui::Checkbox("physical units (u)", &physical)) actions_.toggle_units();
  ImGui::SameLine();
  if (ImGui::Checkbox("large text (t)", &large)) actions_.toggle_large_text();
  if (state.message_shown) {
    if (ImGui::Button("Dismiss the message (Enter)")) actions_.dismiss();
    report_control("dismiss");
  }
}

// The time slider over the frames kept so far: dragging it shows an earlier frame (the run
// pauses); Live (or Play) returns to the running state.
void ControlsPanel::history_controls(const PanelState& state) {
  const FrameHistory& h = state.history;
  const TildeUnits clock = state.run.clock_units();
  if (h.size() == 0) {
    ImGui::TextDisabled("earlier frames: none yet");
    return;
  }
  int index = state.replay >= 0 ? int(state.replay) : int(h.size()) - 1;
  const std::string label = state.replay >= 0 ? shown_time(h.at(size_t(index)).t, clock, state.physical)
                                              : "live";
  if (ImGui::SliderInt("earlier frames", &index, 0, int(h.size()) - 1, label.c_str(),
                       ImGuiSliderFlags_AlwaysClamp))
    actions_.replay(size_t(index));
  report_control("history");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("%zu frames kept, one every %.3g t~ (%.1f of %.0f MiB); arrows step, End: live",
                      h.size(), h.interval(), h.bytes() / 1048576.0, h.byte_budget() / 1048576.0);
  if (state.replay >= 0) {
    ImGui::SameLine();
    if (ImGui::Button("Live")) actions_.live();
    report_control("live");
  }
}

void ControlsPanel::report_control(const std::string& name) {
  if (!print_controls_ || reported_.count(name)) return;
  reported_.insert(name);
  // The widget itself, without its label (window pixels).
  const ImVec2 a = ImGui::GetItemRectMin();
  const ImVec2 b(std::min(ImGui::GetItemRectMax().x, a.x + ImGui::CalcItemWidth()),
                 ImGui::GetItemRectMax().y);
  std::printf("control %s %d %d %d %d\n", name.c_str(), int(a.x) + x_offset_, int(a.y),
              int(b.x) + x_offset_, int(b.y));
  std::fflush(stdout);
}

// A Lua literal of a parameter value, as the console would type it; numbers as strings,
// so that the log shows them as written ("4.2e-35", not its 17 digits).
std::string lua_literal(const ParamSpec& spec, double value) {
  if (spec.kind == ParamKind::Boolean) return format_param_value(spec, value);
  if (spec.kind != ParamKind::Real) return "'" + format_param_value(spec, value) + "'";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.4g", value);  // short in the log, exact when it must be
  const double shown = std::stod(buf);
  if (shown < spec.min || shown > spec.max) std::snprintf(buf, sizeof buf, "%.17g", value);
  return "'" + std::string(buf) + "'";
}

void ControlsPanel::place(int width, int height, int x_offset) {
  width_ = width, height_ = height, x_offset_ = x_offset;
  reported_.clear();  // moved: printed again
}

std::string shown_time(double t_tilde, const TildeUnits& clock, bool physical) {
  char buf[64];
  if (physical) std::snprintf(buf, sizeof buf, "t = %.4g yr", t_tilde * clock.time / si::yr);
  else std::snprintf(buf, sizeof buf, "t~ = %.4g", t_tilde);
  return buf;
}

void ControlsPanel::draw(const PanelState& state) {
  const app::Run& run = state.run;
  ImGui::SetNextWindowPos(ImVec2(0, 0), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(float(width_), float(height_)), ImGuiCond_Always);
  ImGui::SetNextWindowBgAlpha(1.0f);
  ImGui::Begin("controls", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_NoSavedSettings);
  ImGui::PushStyleColor(ImGuiCol_FrameBg, ImVec4(0.84f, 0.86f, 0.90f, 1));
  ImGui::PushItemWidth(std::floor(width_ * 0.4f));  // the rest: the label and its unit
  time_controls(state);
  history_controls(state);
  // A solver started afresh, as the console line solver('name'): run by the view's loop,
  // never inside a step.
  const std::vector<std::string> solvers = app::solver_names();
  ImGui::TextUnformatted(state.in_scene ? "solver (after the scene's script):" : "solver:");
  for (size_t i = 0; i < solvers.size(); ++i) {
    const std::string& name = solvers[i];
    if (i > 0) ImGui::SameLine();
    if (ImGui::Button(name.c_str())) actions_.queue_line("solver('" + name + "')");
  }
  // A reference drawn beside the main solver, as the console line reference('name'); it
  // restarts with the solver, so add it before pressing a solver button (added mid-run it
  // first catches up to the current time).
  ImGui::TextUnformatted("show a reference:");
  for (size_t i = 0; i < solvers.size(); ++i) {
    const std::string& name = solvers[i];
    if (i > 0) ImGui::SameLine();
    const std::string label = "+" + name;
    if (ImGui::Button(label.c_str())) actions_.queue_line("reference('" + name + "')");
  }
  ImGui::Separator();
  for (const std::string& group : shown_groups(run)) {
    if (!ImGui::CollapsingHeader(group.c_str(), group == "layer" ? ImGuiTreeNodeFlags_DefaultOpen : 0))
      continue;
    const auto& table = param_table();
    const std::string solver = run.has_solver() ? run.solver().name() : "";
    for (size_t i = 0; i < table.size(); ++i)
      if (table[i].group == group) {
        // the table's mid-run column: a change of a dimmed one acts when the solver restarts
        const bool dimmed = !solver.empty() && !table[i].acts_mid_run_in(solver);
        if (dimmed) ImGui::PushStyleVar(ImGuiStyleVar_Alpha, 0.6f);
        parameter_control(table[i], run.params().value_at(i));
        if (dimmed) ImGui::PopStyleVar();
      }
  }
  ImGui::PopItemWidth();
  ImGui::PopStyleColor();
  ImGui::End();
}

// The parameter groups of the solvers this view runs: all but the other solvers' own.
std::vector<std::string> ControlsPanel::shown_groups(const app::Run& run) const {
  std::vector<std::string> groups;
  const std::string solver = run.has_solver() ? run.solver().name() : "fd";
  for (const auto& p : param_table()) {
    if ((p.group == "sph" || p.group == "grid") && p.group != solver) continue;
    if (std::find(groups.begin(), groups.end(), p.group) == groups.end()) groups.push_back(p.group);
  }
  return groups;
}

// A slider (checkbox, list) over the table's range: no invalid value can be chosen.
// A drag is one change, set when the slider is let go.
void ControlsPanel::parameter_control(const ParamSpec& spec, double current) {
  ImGui::PushID(spec.name.c_str());
  const std::string label = spec.name + (spec.unit != "1" ? " (" + spec.unit + ")" : "");
  if (spec.kind == ParamKind::Boolean) {
    bool on = current != 0;
    if (ImGui::Checkbox(label.c_str(), &on)) actions_.set_parameter(spec, on ? 1 : 0);
  } else if (spec.kind == ParamKind::Choice) {
    int index = int(current);
    std::string items;
    for (const auto& c : spec.choices) items += c + '\0';
    if (ImGui::Combo(label.c_str(), &index, items.c_str())) actions_.set_parameter(spec, index);
  } else {
    auto editing = editing_.find(spec.name);
    double value = editing != editing_.end() ? editing->second : current;
    const double lo = spec.min, hi = spec.max;
    const ImGuiSliderFlags flags = ImGuiSliderFlags_AlwaysClamp;
    const double low_end = lo > 0 ? lo : spec.default_value > 0 ? spec.default_value * 1e-3 : hi * 1e-6;
    if (spec.kind == ParamKind::Real && hi > 0 && (hi / low_end >= 1e3 || hi < 1e-3)) {
      // Many decades (or tiny values): the slider moves the exponent; 0 stays reachable
      // from the console only.
      double exponent = std::log10(std::clamp(value, low_end, hi));
      const double e_lo = std::log10(low_end), e_hi = std::log10(hi);
      char shown[48];
      std::snprintf(shown, sizeof shown, "%.3g", value);
      if (ImGui::SliderScalar(label.c_str(), ImGuiDataType_Double, &exponent, &e_lo, &e_hi,
                              shown, flags | ImGuiSliderFlags_NoRoundToFormat))
        value = std::clamp(std::pow(10.0, exponent), lo, hi);
    } else if (std::isfinite(lo) && std::isfinite(hi)) {
      const char* format = spec.kind == ParamKind::Integer ? "%.0f" : "%.4g";
      ImGui::SliderScalar(label.c_str(), ImGuiDataType_Double, &value, &lo, &hi, format, flags);
    } else {
      ImGui::DragScalar(label.c_str(), ImGuiDataType_Double, &value,
                        float(std::max(1e-3, std::fabs(value) * 0.01)), &lo, &hi, "%.4g", flags);
    }
    if (spec.kind == ParamKind::Integer) value = std::round(value);
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("%s\nchanges mid-run in: %s", spec.doc.c_str(), describe_mid_run(spec).c_str());
    report_control(spec.name);
    if (ImGui::IsItemActive()) editing_[spec.name] = value;
    if (ImGui::IsItemDeactivatedAfterEdit()) actions_.set_parameter(spec, value);
    if (!ImGui::IsItemActive()) editing_.erase(spec.name);
  }
  ImGui::PopID();
}

}  // namespace adl::window
