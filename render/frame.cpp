#include "render/frame.hpp"

#include <GL/gl.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <backends/imgui_impl_opengl2.h>
#include <imgui.h>

#include "render/hud.hpp"
#include "render/text.hpp"

namespace adl::render {

namespace {
struct NamedLayout {
  const char* name;
  Layout layout;
};
const NamedLayout kLayouts[] = {
    {"profiles", Layout::Profiles},    {"particles", Layout::Particles},
    {"full", Layout::Full},            {"paper-fig1", Layout::PaperFig1},
    {"paper-fig2", Layout::PaperFig2}, {"paper-fig3", Layout::PaperFig3},
};

// Splits [a, b) into n equal cells with gaps, rounded to whole pixels.
std::vector<std::pair<float, float>> split(float a, float b, size_t n, float gap) {
  std::vector<std::pair<float, float>> cells;
  if (n == 0) return cells;
  const float w = (b - a - gap * (n - 1)) / n;
  for (size_t i = 0; i < n; ++i)
    cells.push_back({std::floor(a + i * (w + gap)), std::floor(a + i * (w + gap) + w)});
  return cells;
}

}  // namespace

Layout parse_layout(const std::string& name) {
  for (const auto& l : kLayouts)
    if (name == l.name) return l.layout;
  std::string list;
  for (const auto& n : layout_names()) list += (list.empty() ? "" : ", ") + n;
  throw std::invalid_argument("layout '" + name + "' is not known; allowed are " + list);
}

std::string layout_name(Layout layout) {
  for (const auto& l : kLayouts)
    if (l.layout == layout) return l.name;
  return "?";
}

const std::vector<std::string>& layout_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (const auto& l : kLayouts) v.push_back(l.name);
    return v;
  }();
  return names;
}

struct Renderer::State {
  Fonts fonts;
  Theme theme = Theme::light();
};

Renderer::Renderer(int width, int height, const RendererOptions& options)
    : context_(width, height), state_(std::make_unique<State>()) {
  IMGUI_CHECKVERSION();
  ImGuiContext* previous = ImGui::GetCurrentContext();
  imgui_ = ImGui::CreateContext();
  ImGui::SetCurrentContext(imgui_);
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // no saved layout: every frame starts from the same state
  io.LogFilename = nullptr;
  io.DisplaySize = ImVec2(float(width), float(height));
  const float scale = std::clamp(height / 720.0f * options.text_scale, 0.6f, 4.0f);
  try {
    state_->fonts = load_fonts(*io.Fonts, options.font_path.empty() ? kDefaultFontPath
                                                                    : options.font_path,
                               scale);
  } catch (...) {
    ImGui::DestroyContext(imgui_);
    ImGui::SetCurrentContext(previous);
    throw;
  }
  io.FontDefault = state_->fonts.hud;
  apply_hud_style(ImGui::GetStyle(), scale);
  ImGui_ImplOpenGL2_Init();
}

Renderer::~Renderer() {
  context_.make_current();
  ImGui::SetCurrentContext(imgui_);
  ImGui_ImplOpenGL2_Shutdown();
  ImGui::DestroyContext(imgui_);
}

const Fonts& Renderer::fonts() const { return state_->fonts; }
const Theme& Renderer::theme() const { return state_->theme; }

FrameGeometry Renderer::geometry(const FrameData& frame, Layout layout) const {
  const Fonts& f = state_->fonts;
  const float W = float(width()), H = float(height()), s = f.scale;
  const float margin = std::floor(8 * s), gap = std::floor(10 * s);
  FrameGeometry g;
  float top = margin;
  if (!frame.title.empty()) {
    g.title = {margin, margin, W - margin, std::floor(margin + f.title->FontSize * 1.5f)};
    top = g.title.y1;
  }
  const Rect body{margin, top, W - margin, H - margin};
  const size_t np = frame.panels.size();
  auto one_row = [&](const Rect& r, size_t n) {
    for (const auto& [x0, x1] : split(r.x0, r.x1, n, gap))
      g.panels.push_back(layout_panel(frame.panels[g.panels.size()], {x0, r.y0, x1, r.y1}, f));
  };
  // Up to four panels side by side; five or more in two rows (the first one the fuller).
  auto row_of_panels = [&](const Rect& r, size_t n) {
    if (n <= 4) return one_row(r, n);
    const size_t first = (n + 1) / 2;
    const auto rows = split(r.y0, r.y1, 2, gap);
    one_row({r.x0, rows[0].first, r.x1, rows[0].second}, first);
    one_row({r.x0, rows[1].first, r.x1, rows[1].second}, n - first);
  };
  auto strip_at = [&](const Rect& r) {
    g.has_strip = !frame.particles.empty();
    if (g.has_strip)
      g.strip = layout_strip(frame.particles, r, f);
    else
      g.missing_strip = r;
  };
  switch (layout) {
    case Layout::Profiles:
      row_of_panels(body, np);
      break;
    case Layout::PaperFig2:
      row_of_panels(body, std::min<size_t>(np, 2));
      break;
    case Layout::PaperFig3:
      row_of_panels(body, std::min<size_t>(np, 1));
      break;
    case Layout::PaperFig1: {
      const size_t n = std::min<size_t>(np, 3);
      for (const auto& [y0, y1] : split(body.y0, body.y1, n, 0))
        g.panels.push_back(layout_panel(frame.panels[g.panels.size()], {body.x0, y0, body.x1, y1}, f));
      // Share one plot width so that the z axes line up.
      float x0 = 0, x1 = W;
      for (const auto& p : g.panels) x0 = std::max(x0, p.plot.x0), x1 = std::min(x1, p.plot.x1);
      for (auto& p : g.panels) p.plot.x0 = p.x.p0 = x0, p.plot.x1 = p.x.p1 = x1;
      for (size_t i = 0; i < g.panels.size(); ++i)
        place_legend_and_notes(frame.panels[i], g.panels[i], f);
      break;
    }
    case Layout::Particles: {
      const float strip_h = std::floor(body.height() * 0.5f);
      strip_at({body.x0, body.y0, body.x1, body.y0 + strip_h});
      const float y = body.y0 + strip_h + gap;
      const float hud_w = std::floor(body.width() * 0.4f);
      g.hud = {body.x0, y, body.x0 + hud_w, body.y1};
      g.log = {body.x0 + hud_w + gap, y, body.x1, body.y1};
      break;
    }
    case Layout::Full: {
      const float side_w = std::floor(std::max(300.0f * s, body.width() * 0.24f));
      const Rect left{body.x0, body.y0, body.x1 - side_w - gap, body.y1};
      const float strip_h = frame.particles.empty() ? 0 : std::floor(left.height() * 0.26f);
      if (strip_h > 0) strip_at({left.x0, left.y0, left.x1, left.y0 + strip_h});
      row_of_panels({left.x0, left.y0 + (strip_h > 0 ? strip_h + gap : 0), left.x1, left.y1}, np);
      const float hud_h = std::floor(body.height() * 0.62f);
      g.hud = {left.x1 + gap, body.y0, body.x1, body.y0 + hud_h};
      g.log = {left.x1 + gap, body.y0 + hud_h + gap, body.x1, body.y1};
      break;
    }
  }
  return g;
}

const Image& Renderer::render(const FrameData& frame, Layout layout) {
  return render(frame, layout, PointerInput{}, nullptr);
}

const Image& Renderer::render(const FrameData& frame, Layout layout, const PointerInput& pointer,
                              const std::function<void()>& controls) {
  context_.make_current();
  ImGui::SetCurrentContext(imgui_);
  const FrameGeometry g = geometry(frame, layout);
  const Fonts& f = state_->fonts;
  const Theme& theme = state_->theme;
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(float(width()), float(height()));
  io.DeltaTime = 1.0f / 60.0f;  // fixed: nothing in the frame depends on the clock
  io.MousePos = ImVec2(pointer.x, pointer.y);
  for (int b = 0; b < 3; ++b) io.MouseDown[b] = pointer.buttons[b];
  io.MouseWheel = pointer.wheel;
  ImGui_ImplOpenGL2_NewFrame();
  ImGui::NewFrame();
  std::vector<SolidFill> fills;
  if (!frame.title.empty()) {
    Canvas canvas("title", g.title, &fills);
    draw_text_aligned(canvas.get(int(4 * frame.title.size() + 16)), {f.title, f.small},
                      ImVec2(g.title.x0 + 4 * f.scale, 0.5f * (g.title.y0 + g.title.y1)), 0, 0.5f,
                      theme.text, frame.title);
  }
  if (g.has_strip) {
    Canvas canvas("strip", g.strip.outer, &fills);
    draw_strip(canvas, frame.particles, g.strip, f, theme);
  }
  if (g.missing_strip.width() > 0) {
    Canvas canvas("strip", g.missing_strip, &fills);
    const Rect& r = g.missing_strip;
    draw_text_aligned(canvas.get(256), {f.label, f.small},
                      ImVec2(0.5f * (r.x0 + r.x1), 0.5f * (r.y0 + r.y1)), 0.5f, 0.5f,
                      theme.muted_text, "no particles in this run");
  }
  for (size_t i = 0; i < g.panels.size(); ++i) {
    Canvas canvas("panel" + std::to_string(i), g.panels[i].outer, &fills);
    draw_panel(canvas, frame.panels[i], g.panels[i], f, theme);
  }
  if (g.hud.width() > 0) draw_hud_panel("hud", frame.hud_title, frame.hud, g.hud, f, theme, fills);
  if (g.log.width() > 0) draw_log_panel("log", frame.log, g.log, f, theme, fills);
  if (controls) controls();
  ImGui::Render();

  glViewport(0, 0, width(), height());
  glDisable(GL_SCISSOR_TEST);
  const ImVec4 bg = ImGui::ColorConvertU32ToFloat4(theme.frame_background);
  glClearColor(bg.x, bg.y, bg.z, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  // Opaque rectangles, in order, as scissored clears (GL rows count from the bottom).
  glEnable(GL_SCISSOR_TEST);
  for (const SolidFill& fill : fills) {
    const ImVec4 c = ImGui::ColorConvertU32ToFloat4(fill.color);
    const int x0 = std::clamp(int(fill.rect.x0), 0, width()), x1 = std::clamp(int(fill.rect.x1), 0, width());
    const int y0 = std::clamp(int(fill.rect.y0), 0, height()), y1 = std::clamp(int(fill.rect.y1), 0, height());
    if (x1 <= x0 || y1 <= y0) continue;
    glScissor(x0, height() - y1, x1 - x0, y1 - y0);
    glClearColor(c.x, c.y, c.z, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
  }
  glDisable(GL_SCISSOR_TEST);
  ImGui_ImplOpenGL2_RenderDrawData(ImGui::GetDrawData());
  glDisable(GL_SCISSOR_TEST);
  return context_.finish_frame();
}

}  // namespace adl::render
