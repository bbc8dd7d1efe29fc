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

void ControlsPanel::draw(const PanelState& state) {
  const app::Run& run = state.run;
  ImGui::SetNextWindowPos(ImVec2(0, 0), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(float(width_), float(height_)), ImGuiCond_Always);
  ImGui::SetNextWindowBgAlpha(1.0f);
  ImGui::Begin("controls", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_NoSavedSettings);
  ImGui::PushStyleColor(ImGuiCol_FrameBg, ImVec4(0.84f, 0.86f, 0.90f, 1));
  ImGui::PushItemWidth(std::floor(width_ * 0.5f));
  const double t = run.time();
  const double yr = run.clock_units().time / si::yr;  // the run's clock (app/session/run.hpp)
  ImGui::Text("t~ = %.4g  (%.3g yr)", t, t * yr);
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
  if (ImGui::Button("PNG")) actions_.png();
  report_control("png");
  ImGui::SameLine();
  if (ImGui::Button("Snapshot")) actions_.snapshot();
  report_control("snapshot");
  ImGui::SameLine();
  if (ImGui::Button(state.recording ? "Stop movie" : "Record movie")) actions_.toggle_movie();
  report_control("movie");
  // A solver started afresh, as the console line solver('name'): run by the view's loop,
  // never inside a step.
  ImGui::TextUnformatted(state.in_scene ? "solver (after the scene's script):" : "solver:");
  for (const auto& name : app::solver_names()) {
    ImGui::SameLine();
    if (ImGui::Button(name.c_str())) actions_.queue_line("solver('" + name + "')");
  }
  // A reference drawn beside the main solver, as the console line reference('name'); it
  // restarts with the solver, so add it before pressing a solver button (added mid-run it
  // first catches up to the current time).
  ImGui::TextUnformatted("show a reference:");
  for (const auto& name : app::solver_names()) {
    ImGui::SameLine();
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
