#include "window/screen.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace adl::window {
namespace {
// SDL's drivers that show nothing: without --offscreen they mean there is no display.
bool invisible_driver(const std::string& d) { return d == "offscreen" || d == "dummy" || d == "evdev"; }
const SDL_Color kBars{40, 40, 44, 255};  // the letterbox around the frame
}  // namespace

ScreenLayout layout_screen(int width, int height, int panel_width, double aspect) {
  ScreenLayout l;
  panel_width = std::clamp(panel_width, 0, width);
  l.panel = {width - panel_width, 0, panel_width, height};
  l.frame_area = {0, 0, width - panel_width, height};
  const int aw = l.frame_area.w, ah = l.frame_area.h;
  int fw = aw, fh = int(std::lround(aw / aspect));
  if (fh > ah) fh = ah, fw = int(std::lround(ah * aspect));
  l.frame = {(aw - fw) / 2, (ah - fh) / 2, std::max(fw, 1), std::max(fh, 1)};
  return l;
}

Screen::Screen(const std::string& title, int width, int height, bool offscreen) {
  SDL_SetHint(SDL_HINT_FRAMEBUFFER_ACCELERATION, "0");  // no GLX next to OSMesa
  if (offscreen) SDL_SetHint(SDL_HINT_VIDEODRIVER, "offscreen");
  const char* display = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  const bool named_driver = std::getenv("SDL_VIDEODRIVER") != nullptr;
  if (!offscreen && !named_driver && !(display && *display) && !(wayland && *wayland))
    throw NoDisplay("no display to open a window on (DISPLAY and WAYLAND_DISPLAY are unset)");
  if (SDL_Init(SDL_INIT_VIDEO) != 0)
    throw NoDisplay(std::string("SDL cannot open the display: ") + SDL_GetError());
  driver_ = SDL_GetCurrentVideoDriver() ? SDL_GetCurrentVideoDriver() : "";
  if (!offscreen && invisible_driver(driver_)) {
    SDL_Quit();
    throw NoDisplay("no display to open a window on (SDL found only its '" + driver_ + "' driver)");
  }
  SDL_Rect usable;
  if (!offscreen && SDL_GetDisplayUsableBounds(0, &usable) == 0) {
    width = std::min(width, usable.w);
    height = std::min(height, std::max(240, usable.h - 40));  // room for the title bar
  }
  window_ = SDL_CreateWindow(title.c_str(), SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED, width,
                             height, SDL_WINDOW_SHOWN | SDL_WINDOW_RESIZABLE);
  if (window_) {
    SDL_SetWindowMinimumSize(window_, 320, 200);
    sdl_ = SDL_CreateRenderer(window_, -1, SDL_RENDERER_SOFTWARE);
  }
  if (!sdl_) {
    const std::string error = SDL_GetError();
    close();
    throw std::runtime_error("no window: " + error);
  }
}

Screen::~Screen() { close(); }

int Screen::width() const {
  int w = 0, h = 0;
  SDL_GetRendererOutputSize(sdl_, &w, &h);
  return w;
}
int Screen::height() const {
  int w = 0, h = 0;
  SDL_GetRendererOutputSize(sdl_, &w, &h);
  return h;
}

void Screen::toggle_fullscreen() {
  fullscreen_ = !fullscreen_;
  SDL_SetWindowFullscreen(window_, fullscreen_ ? SDL_WINDOW_FULLSCREEN_DESKTOP : 0);
}

void Screen::upload(SDL_Texture*& texture, int& w, int& h, const render::Image& image) {
  if (!texture || w != image.width || h != image.height) {
    if (texture) SDL_DestroyTexture(texture);
    texture = SDL_CreateTexture(sdl_, SDL_PIXELFORMAT_RGBA32, SDL_TEXTUREACCESS_STREAMING,
                                image.width, image.height);
    if (!texture) throw std::runtime_error(std::string("no texture: ") + SDL_GetError());
    SDL_SetTextureBlendMode(texture, SDL_BLENDMODE_NONE);
    w = image.width, h = image.height;
  }
  SDL_UpdateTexture(texture, nullptr, image.rgba.data(), image.width * 4);
}
void Screen::set_frame(const render::Image& image) { upload(frame_, frame_w_, frame_h_, image); }
void Screen::set_panel(const render::Image& image) { upload(panel_, panel_w_, panel_h_, image); }

void Screen::present(const ScreenLayout& l) {
  SDL_SetRenderDrawColor(sdl_, kBars.r, kBars.g, kBars.b, kBars.a);
  SDL_RenderClear(sdl_);
  // A frame drawn for another size (a resize in progress) is scaled, smoothly.
  if (frame_) {
    SDL_SetTextureScaleMode(frame_, SDL_ScaleModeLinear);
    SDL_RenderCopy(sdl_, frame_, nullptr, &l.frame);
  }
  if (panel_ && l.panel.w > 0) SDL_RenderCopy(sdl_, panel_, nullptr, &l.panel);
  SDL_RenderPresent(sdl_);
}

render::Image Screen::read_back(const SDL_Rect& rect) {
  render::Image image;
  image.width = rect.w;
  image.height = rect.h;
  image.rgba.resize(size_t(rect.w) * rect.h * 4);
  if (SDL_RenderReadPixels(sdl_, &rect, SDL_PIXELFORMAT_RGBA32, image.rgba.data(), rect.w * 4) != 0)
    throw std::runtime_error(std::string("reading the window back: ") + SDL_GetError());
  return image;
}

void Screen::close() {
  if (frame_) SDL_DestroyTexture(frame_);
  if (panel_) SDL_DestroyTexture(panel_);
  if (sdl_) SDL_DestroyRenderer(sdl_);
  if (window_) SDL_DestroyWindow(window_);
  frame_ = panel_ = nullptr;
  sdl_ = nullptr;
  window_ = nullptr;
  SDL_Quit();
}

}  // namespace adl::window
