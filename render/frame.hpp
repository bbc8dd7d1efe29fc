#pragma once
// FrameData -> pixels. Layouts by name:
//   profiles     the profile panels side by side, frame title on top
//   particles    the particle strip, heads-up and log panels
//   full         strip and panels on the left, heads-up and log on the right
//   paper-fig1   panels stacked, sharing the z axis (paper Fig. 1)
//   paper-fig2   panels side by side, (a) and (b) (paper Fig. 2)
//   paper-fig3   the first panel alone (paper Fig. 3)
// Everything (plots, text, heads-up) is one Dear ImGui frame rendered by the OpenGL2
// backend into an OSMesa buffer: the same input gives byte-identical pixels.
#include <cfloat>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "render/context.hpp"
#include "render/frame_data.hpp"
#include "render/plot.hpp"

struct ImGuiContext;

namespace adl::render {

enum class Layout { Profiles, Particles, Full, PaperFig1, PaperFig2, PaperFig3 };

// Throws std::invalid_argument listing the names when name is not a layout.
Layout parse_layout(const std::string& name);
std::string layout_name(Layout layout);
const std::vector<std::string>& layout_names();

// Where the parts of a frame go, in pixels.
struct FrameGeometry {
  Rect title;                          // empty when the frame has no title
  std::vector<PanelGeometry> panels;   // one per drawn panel
  bool has_strip = false;
  StripGeometry strip;
  Rect missing_strip;                  // where the strip would be, when it has no rows
  Rect hud, log;                       // zero-sized when the layout has none
};

// The pointer as Dear ImGui sees it, in frame pixels (window mode). The default, no
// pointer and no button, is what every headless frame gets.
struct PointerInput {
  float x = -FLT_MAX, y = -FLT_MAX;
  bool buttons[3] = {false, false, false};  // left, right, middle
  float wheel = 0;                          // vertical scroll, in lines
};

struct RendererOptions {
  std::string font_path;  // empty: DejaVu Sans of fonts-dejavu-core
  float text_scale = 1.0f;  // text (and its margins) times this; the window's large-text mode
};

class Renderer {
 public:
  // Creates the off-screen context and the font atlas; font sizes follow height / 720
  // (times options.text_scale).
  Renderer(int width, int height, const RendererOptions& options = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  int width() const { return context_.width(); }
  int height() const { return context_.height(); }
  // Draws the frame and returns its pixels (valid until the next render).
  const Image& render(const FrameData& frame, Layout layout);
  // The same, with the pointer given and `controls` (Dear ImGui calls, interactive
  // widgets) run after the frame's panels, so they are drawn on top (window mode).
  const Image& render(const FrameData& frame, Layout layout, const PointerInput& pointer,
                      const std::function<void()>& controls);
  // Geometry of a frame in a layout, as render() lays it out.
  FrameGeometry geometry(const FrameData& frame, Layout layout) const;
  // The fonts and theme frames are drawn with (for parts drawn by `controls`).
  const Fonts& fonts() const;
  const Theme& theme() const;

 private:
  GlContext context_;
  ImGuiContext* imgui_ = nullptr;
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace adl::render
