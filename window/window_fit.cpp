#include "window/window_fit.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace adl::window {
namespace {
constexpr double kFrameAspect = 16.0 / 9;  // the frame's, as movies and `--frames`
constexpr float kReadableScale = 0.8f;     // fonts never under 0.8 of their 720-row size (12 px labels)
constexpr float kLargeText = 1.3f;         // --large-text, key t (more crowds the full layout)
constexpr float kLargePanelText = 1.2f;    // the panel's (the frame is what the audience reads)
constexpr int kPanelWidth = 360;           // the control panel at 720 rows, normal text
constexpr float kPanelShare = 0.36f;       // of the window's width at most

bool differs(const std::unique_ptr<render::Renderer>& r, const SDL_Rect& rect) {
  return !r || r->width() != rect.w || r->height() != rect.h;
}
}  // namespace

float WindowFit::text_scale(int rows, float large) const {
  return std::max(large_text_ ? large : 1.0f, kReadableScale * 720.0f / float(std::max(rows, 1)));
}

render::PointerInput WindowFit::panel_pointer(const bool pressed[3], float wheel) const {
  render::PointerInput pointer;
  int mx = 0, my = 0;
  const Uint32 buttons = SDL_GetMouseState(&mx, &my);
  const SDL_Rect& p = layout_.panel;
  pointer.x = float(mx - p.x) * float(panel_->width()) / float(std::max(p.w, 1));
  pointer.y = float(my - p.y) * float(panel_->height()) / float(std::max(p.h, 1));
  pointer.buttons[0] = pressed[0] || (buttons & SDL_BUTTON(SDL_BUTTON_LEFT));
  pointer.buttons[1] = pressed[1] || (buttons & SDL_BUTTON(SDL_BUTTON_RIGHT));
  pointer.buttons[2] = pressed[2] || (buttons & SDL_BUTTON(SDL_BUTTON_MIDDLE));
  pointer.wheel = wheel;
  return pointer;
}

bool WindowFit::fit(int w, int h, bool panel_shown, bool large_text, bool settled) {
  large_text_ = large_text;
  const int panel = !panel_shown ? 0
      : std::min(int(std::lround(kPanelWidth * h / 720.0f * text_scale(h, kLargePanelText))),
                 int(w * kPanelShare));
  layout_ = layout_screen(w, h, panel, kFrameAspect);
  const SDL_Rect& f = layout_.frame;
  const SDL_Rect& p = layout_.panel;
  bool made = false;
  if (!frame_ || (settled && (differs(frame_, f) || frame_scale_ != text_scale(f.h, kLargeText)))) {
    render::RendererOptions options;
    options.text_scale = frame_scale_ = text_scale(f.h, kLargeText);
    frame_ = std::make_unique<render::Renderer>(f.w, f.h, options);
    made = true;
  }
  if (p.w > 0 && (!panel_ || (settled && (differs(panel_, p) || panel_scale_ != text_scale(p.h, kLargePanelText))))) {
    render::RendererOptions options;
    options.text_scale = panel_scale_ = text_scale(p.h, kLargePanelText);
    panel_ = std::make_unique<render::Renderer>(p.w, p.h, options);
    made = true;
  }
  if (made && print_layout_) {
    std::printf("layout window %d %d frame %d %d %d %d panel %d %d %d %d text %.6g\n", w, h, f.x, f.y,
                f.w, f.h, p.x, p.y, p.w, p.h, frame_scale_);
    std::fflush(stdout);
  }
  return made;
}

}  // namespace adl::window
