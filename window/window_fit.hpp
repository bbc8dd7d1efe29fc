#pragma once
// The window's layout for its size and the two renderers drawn at it (docs/window.md): the
// frame (its aspect kept, letterboxed) and the control panel, each with its text scale:
// larger in large-text mode, and never under a readable size.
#include <memory>

#include "render/frame.hpp"
#include "window/screen.hpp"

namespace adl::window {

class WindowFit {
 public:
  explicit WindowFit(bool print_layout) : print_layout_(print_layout) {}
  // The layout of a width x height window; the renderers made afresh at the new sizes only
  // when `settled` (a resize in progress shows the old pixels scaled) or when there are
  // none. True when a renderer was made (what it shows must be drawn again).
  bool fit(int width, int height, bool panel_shown, bool large_text, bool settled);

  const ScreenLayout& layout() const { return layout_; }
  render::Renderer& frame() { return *frame_; }
  render::Renderer& panel() { return *panel_; }
  const render::Renderer& panel() const { return *panel_; }
  bool has_panel() const { return layout_.panel.w > 0 && panel_; }
  float frame_text_scale() const { return frame_scale_; }
  // The pointer in the panel renderer's pixels (scaled while a resize settles), from SDL's
  // window state (not the global one: frozen during a drag under Xvfb); `pressed`: buttons
  // pressed since the last update (left, right, middle).
  render::PointerInput panel_pointer(const bool pressed[3], float wheel) const;

 private:
  float text_scale(int rows, float large) const;

  bool print_layout_, large_text_ = false;
  ScreenLayout layout_;
  std::unique_ptr<render::Renderer> frame_, panel_;
  float frame_scale_ = 1, panel_scale_ = 1;
};

}  // namespace adl::window
