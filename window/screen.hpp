#pragma once
// The SDL side of the window (docs/window.md): a resizable window, the frame and the control
// panel as two textures, copied by SDL's software renderer (no GLX next to OSMesa). The
// frame keeps its aspect: scaled into the area left of the panel, letterboxed.
#include <SDL.h>

#include <stdexcept>
#include <string>

#include "render/context.hpp"
#include "window/view.hpp"

namespace adl::window {

// Where the parts go, in window pixels.
struct ScreenLayout {
  SDL_Rect frame_area{0, 0, 0, 0};  // left of the panel
  SDL_Rect frame{0, 0, 0, 0};       // the frame, its aspect kept, centred in frame_area
  SDL_Rect panel{0, 0, 0, 0};       // empty when the panel is hidden
};
// The layout of a width x height window with a panel panel_width wide (0: hidden) and a
// frame of aspect width / height.
ScreenLayout layout_screen(int width, int height, int panel_width, double aspect);

class Screen {
 public:
  // Opens the window at width x height, shrunk to fit the display's usable area. Throws
  // NoDisplay without a display, unless `offscreen` (SDL's offscreen driver, no window
  // shown: tests).
  Screen(const std::string& title, int width, int height, bool offscreen);
  ~Screen();
  Screen(const Screen&) = delete;
  Screen& operator=(const Screen&) = delete;

  int width() const;
  int height() const;
  const std::string& driver() const { return driver_; }
  void toggle_fullscreen();

  // The pixels of the frame and of the panel (textures resized to the image).
  void set_frame(const render::Image& image);
  void set_panel(const render::Image& image);
  // Bars, frame (scaled into layout.frame) and panel; then shown.
  void present(const ScreenLayout& layout);
  // The window's pixels in `rect`, as shown.
  render::Image read_back(const SDL_Rect& rect);

 private:
  void upload(SDL_Texture*& texture, int& w, int& h, const render::Image& image);
  void close();

  SDL_Window* window_ = nullptr;
  SDL_Renderer* sdl_ = nullptr;
  SDL_Texture* frame_ = nullptr;
  SDL_Texture* panel_ = nullptr;
  int frame_w_ = 0, frame_h_ = 0, panel_w_ = 0, panel_h_ = 0;
  bool fullscreen_ = false;
  std::string driver_;
};

}  // namespace adl::window
