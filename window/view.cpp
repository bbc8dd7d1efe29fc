#include "window/view.hpp"

#include <SDL.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <map>
#include <memory>
#include <stdexcept>

#include "app/pictures/profile_frames.hpp"
#include "app/session/lua_session.hpp"
#include "app/session/run_pictures.hpp"
#include "render/frame.hpp"
#include "render/output.hpp"
#include "solver/io/csv.hpp"
#include "window/console_input.hpp"
#include "window/controls_panel.hpp"

namespace adl::window {
namespace {
using app::LuaSession;
using app::Run;
using app::RunPictures;
using app::short_number;
using Clock = std::chrono::steady_clock;

// Thrown from inside the run (through the scene's Lua calls) to restart or to quit.
const char* const kRestartSignal = "adlayer view: restart requested";
const char* const kQuitSignal = "adlayer view: quit requested";
constexpr double kFrameInterval = 1.0 / 60;  // the window shows at most 60 frames a second
struct ViewSignal : std::runtime_error {
  using std::runtime_error::runtime_error;
};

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

class View {
 public:
  explicit View(const ViewOptions& o)
      : o_(o),
        layout_(render::parse_layout(o.layout)),
        controls_width_(std::max(300, int(std::lround(380.0 * o.height / 720.0)))),
        frame_renderer_(o.width, o.height),
        controls_renderer_(controls_width_, o.height),
        controls_(controls_width_, o.height, o.width, o.print_controls, panel_actions()) {
    playing_ = !o.start_paused;
    speed_ = o.speed;
    SDL_SetHint(SDL_HINT_FRAMEBUFFER_ACCELERATION, "0");  // no GLX next to OSMesa
    if (SDL_Init(SDL_INIT_VIDEO) != 0)
      throw std::runtime_error(std::string("no window: SDL cannot open the display (") +
                               SDL_GetError() + "); set DISPLAY or run under xvfb-run");
    const std::string title = "adlayer view" + (o.scene.empty() ? "" : "  " + o.scene);
    window_ = SDL_CreateWindow(title.c_str(), SDL_WINDOWPOS_UNDEFINED, SDL_WINDOWPOS_UNDEFINED,
                               o.width + controls_width_, o.height, SDL_WINDOW_SHOWN);
    if (window_) sdl_ = SDL_CreateRenderer(window_, -1, SDL_RENDERER_SOFTWARE);
    if (sdl_) {
      frame_texture_ = SDL_CreateTexture(sdl_, SDL_PIXELFORMAT_RGBA32, SDL_TEXTUREACCESS_STREAMING,
                                         o.width, o.height);
      controls_texture_ = SDL_CreateTexture(sdl_, SDL_PIXELFORMAT_RGBA32,
                                            SDL_TEXTUREACCESS_STREAMING, controls_width_, o.height);
    }
    if (!frame_texture_ || !controls_texture_) {
      const std::string error = SDL_GetError();
      close_sdl();
      throw std::runtime_error("no window: " + error);
    }
    SDL_SetTextureBlendMode(frame_texture_, SDL_BLENDMODE_NONE);
    SDL_SetTextureBlendMode(controls_texture_, SDL_BLENDMODE_NONE);
    started_ = Clock::now();
  }
  ~View() { close_sdl(); }

  // Runs the scene, then goes on live, until the window is closed.
  int run() {
    bool scene_pending = true;
    while (!quit_) {
      restart_ = false;
      if (scene_pending) start_session();
      scene_pending = false;
      try {
        run_typed_lines();
        if (run_->has_solver() && (playing_ || step_requested_) && !quit_ && !restart_)
          run_->advance_to(run_->time() + o_.step);  // on_step() paces it
        else if (wall_seconds() - last_present_ >= kFrameInterval)
          pump();
        else
          SDL_Delay(1);
      } catch (const ViewSignal&) {
      } catch (const std::exception& e) {
        std::printf("view: %s (paused)\n", e.what());
        playing_ = false;
      }
      if (restart_) scene_pending = true;
    }
    stop_movie();
    const double wall = std::chrono::duration<double>(Clock::now() - started_).count();
    std::printf("view: closed after %ld frames in %.1f s (%.1f frames per second; %.1f a second "
                "with a new state)\n",
                presented_, wall, presented_ / std::max(wall, 1e-9), drawn_ / std::max(wall, 1e-9));
    return 0;
  }

 private:
  // A fresh Run and Lua session, the window's parameter changes kept (locked like --set),
  // and the scene run with the window updated at every step.
  void start_session() {
    lua_.reset();
    run_ = std::make_unique<Run>(Params(), o_.scene);
    run_->command_line = "adlayer view" + (o_.scene.empty() ? "" : " " + o_.scene);
    run_->out_dir = o_.out_dir;
    run_->quiet = true;
    lua_ = std::make_unique<LuaSession>(*run_, o_.out_dir);
    for (const auto& nv : o_.sets) lua_->set_locked(nv);  // checked by parse_view_options
    for (const auto& [name, value] : window_values_) lua_->set_locked(name, value);
    pictures_ = std::make_unique<RunPictures>();
    shown_state_.clear();
    logged_ = 0;
    held_ = false;
    run_->every(o_.step, [this] { on_step(); }, app::Run::Owner::Host);
    reanchor();
    in_scene_ = true;
    std::string error;
    const bool ok = o_.scene.empty() ? lua_->run_string("solver('fd')", "=view", &error)
                                     : lua_->run_file(o_.scene, &error);
    in_scene_ = false;
    if (!ok && error.find(kRestartSignal) != std::string::npos) restart_ = true;
    else if (!ok && error.find(kQuitSignal) != std::string::npos) quit_ = true;
    else if (!ok) std::printf("view: scene error: %s\n(the window goes on)\n", error.c_str());
    else std::printf("view: the scene's script ended at t~ = %g; the run goes on live\n", run_->time());
    std::fflush(stdout);
  }

  double wall_seconds() const { return std::chrono::duration<double>(Clock::now() - started_).count(); }
  void reanchor() {
    anchor_wall_ = wall_seconds();
    anchor_time_ = run_ ? run_->time() : 0.0;
  }
  double target_time() {
    const double target = anchor_time_ + speed_ * (wall_seconds() - anchor_wall_);
    if (target - run_->time() > 0.25 * speed_) reanchor();  // the solver cannot keep up
    return std::max(run_->time(), anchor_time_ + speed_ * (wall_seconds() - anchor_wall_));
  }

  // Every step of t~: keeps the simulated time at speed x wall time, shows frames (at most
  // ~60 per second while computing), waits while paused, throws to restart or quit.
  void on_step() {
    if (o_.hold_at >= 0 && !held_ && run_->time() >= o_.hold_at - 1e-9) hold();
    while (true) {
      const bool behind = playing_ && run_->time() < target_time();
      // Behind the wall clock: 30 frames a second, the rest of the time to the solver.
      const bool frame_due = wall_seconds() - last_present_ >= (behind ? 2 : 1) * kFrameInterval;
      if (behind && !frame_due) return;
      if (frame_due) {
        pump();
        if (quit_) throw ViewSignal(kQuitSignal);
        if (restart_) throw ViewSignal(kRestartSignal);
      }
      if (step_requested_) {
        step_requested_ = false;
        return;
      }
      // After the scene the view's own loop pauses and runs typed commands.
      if (!in_scene_ && (!playing_ || !waiting_lines_.empty())) return;
      if (playing_ && run_->time() < target_time()) return;
      SDL_Delay(1);
    }
  }

  void hold() {
    playing_ = false;
    held_ = true;
    pump();  // the frame of this state, on screen
    if (!o_.dump_frame.empty()) {
      render::write_png(o_.dump_frame, shown_frame());
      std::printf("view: wrote the shown frame to %s\n", o_.dump_frame.c_str());
    }
    if (!o_.dump_headless.empty()) {
      render::Renderer headless(o_.width, o_.height);
      render::write_png(o_.dump_headless, headless.render(shown_data_, layout_));
      std::printf("view: wrote the headless frame to %s\n", o_.dump_headless.c_str());
    }
    std::printf("view: held at t~ = %g\n", run_->time());
    std::fflush(stdout);
  }

  std::string frame_state() const {
    char buf[96];
    std::snprintf(buf, sizeof buf, "%p %.17g %zu", static_cast<const void*>(&run_->solver()),
                  run_->time(), run_->log().size());
    std::string key = buf;
    for (const auto& [name, value] : run_->params().changed()) key += " " + name + "=" + value;
    return key;
  }

  // The frame of the state, built as a scene's frame() builds it.
  render::FrameData frame_data() { return pictures_->build(*run_); }

  // The frame pixels as the window holds them (read back from SDL's renderer).
  render::Image shown_frame() {
    render::Image image;
    image.width = o_.width;
    image.height = o_.height;
    image.rgba.resize(size_t(o_.width) * o_.height * 4);
    const SDL_Rect rect{0, 0, o_.width, o_.height};
    if (SDL_RenderReadPixels(sdl_, &rect, SDL_PIXELFORMAT_RGBA32, image.rgba.data(), o_.width * 4) != 0)
      throw std::runtime_error(std::string("reading the window back: ") + SDL_GetError());
    return image;
  }

  // One window update: events, console lines, the control panel, the frame, present.
  void pump() {
    last_present_ = wall_seconds();  // frames are due 1/60 s after the start of the last one
    render::PointerInput pointer;
    SDL_Event e;
    bool pressed[3] = {false, false, false};
    bool exposed = presented_ == 0;
    while (SDL_PollEvent(&e)) {
      if (e.type == SDL_QUIT) quit_ = true;
      if (e.type == SDL_WINDOWEVENT && e.window.event == SDL_WINDOWEVENT_CLOSE) quit_ = true;
      if (e.type == SDL_WINDOWEVENT && e.window.event == SDL_WINDOWEVENT_EXPOSED) exposed = true;
      if (e.type == SDL_MOUSEBUTTONDOWN && e.button.button >= 1 && e.button.button <= 3)
        pressed[e.button.button == SDL_BUTTON_LEFT ? 0 : e.button.button == SDL_BUTTON_RIGHT ? 1 : 2] = true;
      if (e.type == SDL_MOUSEWHEEL) pointer.wheel += float(e.wheel.y);
      if (e.type == SDL_KEYDOWN) key(e.key.keysym.sym);
    }
    // The pointer from SDL's window state, not the global one (frozen during a drag under Xvfb).
    int mx = 0, my = 0;
    const Uint32 buttons = SDL_GetMouseState(&mx, &my);
    pointer.x = float(mx - o_.width);
    pointer.y = float(my);
    pointer.buttons[0] = pressed[0] || (buttons & SDL_BUTTON(SDL_BUTTON_LEFT));
    pointer.buttons[1] = pressed[1] || (buttons & SDL_BUTTON(SDL_BUTTON_RIGHT));
    pointer.buttons[2] = pressed[2] || (buttons & SDL_BUTTON(SDL_BUTTON_MIDDLE));
    console_lines();
    echo_log();

    const double now = wall_seconds();
    while (frame_times_.size() > 1 && now - frame_times_.front() > 1.0) frame_times_.pop_front();
    const render::Image& controls =
        controls_renderer_.render(render::FrameData{}, render::Layout::Profiles, pointer,
                                  [this] { controls_.draw(panel_state()); });
    bool changed = exposed || controls.rgba != shown_controls_;
    if (changed) {
      SDL_UpdateTexture(controls_texture_, nullptr, controls.rgba.data(), controls_width_ * 4);
      shown_controls_ = controls.rgba;
    }
    // The frame is drawn again only when the state changed (time, log, parameters, solver).
    if (run_->has_solver()) {
      const std::string state = frame_state();
      if (state != shown_state_) {
        shown_data_ = frame_data();
        const render::Image& frame = frame_renderer_.render(shown_data_, layout_);
        SDL_UpdateTexture(frame_texture_, nullptr, frame.rgba.data(), o_.width * 4);
        shown_state_ = state;
        ++drawn_;
        changed = true;
        if (movie_) movie_add(frame);
      }
    }
    if (changed) {  // nothing new: the window keeps its pixels, no copy to the screen
      SDL_RenderClear(sdl_);
      const SDL_Rect frame_rect{0, 0, o_.width, o_.height};
      const SDL_Rect controls_rect{o_.width, 0, controls_width_, o_.height};
      SDL_RenderCopy(sdl_, frame_texture_, nullptr, &frame_rect);
      SDL_RenderCopy(sdl_, controls_texture_, nullptr, &controls_rect);
    }
    if (png_requested_ && run_->has_solver()) write_picture(shown_frame());
    png_requested_ = false;
    if (!pending_snapshot_.empty()) snapshot();
    if (changed) {
      SDL_RenderPresent(sdl_);
      ++presented_;
      frame_times_.push_back(now);
    }
  }

  void key(SDL_Keycode k) {
    if (k == SDLK_ESCAPE || k == SDLK_q) quit_ = true;
    else if (k == SDLK_SPACE) toggle_play();
    else if (k == SDLK_PERIOD || k == SDLK_RIGHT) step_requested_ = true;
    else if (k == SDLK_r) restart_ = true;
    else if (k == SDLK_p) png_requested_ = true;
  }
  void toggle_play() {
    playing_ = !playing_;
    reanchor();
  }

  // The control panel's view of the window, and what its widgets do here.
  PanelState panel_state() const {
    const double fps = frame_times_.size() > 1
                           ? (frame_times_.size() - 1) / (frame_times_.back() - frame_times_.front())
                           : 0.0;
    return {*run_, fps, playing_, held_, bool(movie_), in_scene_, speed_};
  }
  PanelActions panel_actions() {
    PanelActions a;
    a.toggle_play = [this] { toggle_play(); };
    a.step = [this] { step_requested_ = true; };
    a.restart = [this] { restart_ = true; };
    a.png = [this] { png_requested_ = true; };
    a.snapshot = [this] { pending_snapshot_ = output_name("h5"); };
    a.toggle_movie = [this] { movie_ ? stop_movie() : start_movie(); };
    a.set_speed = [this](double speed) {
      speed_ = speed;
      reanchor();
    };
    a.queue_line = [this](const std::string& line) { waiting_lines_.push_back(line); };
    a.set_parameter = [this](const ParamSpec& spec, double value) { set_parameter(spec, value); };
    return a;
  }

  // Typed commands run in the console's Lua session. Inside a step only set() runs at
  // once (any other call could replace the solver mid-step); the others, and what follows
  // them, wait for the view's own loop, that is for the end of the scene's script.
  void console_lines() {
    std::string line;
    while (console_.next(line)) {
      const size_t start = line.find_first_not_of(" \t");
      if (start == std::string::npos) continue;
      if (line == "quit" || line == "exit" || line == "quit()") quit_ = true;
      else if (waiting_lines_.empty() && line.compare(start, 4, "set(") == 0) run_typed(line);
      else waiting_lines_.push_back(line);
    }
  }
  void run_typed_lines() {
    while (!waiting_lines_.empty() && !quit_ && !restart_) {
      const std::string line = waiting_lines_.front();
      waiting_lines_.pop_front();
      run_typed(line);
    }
  }
  void run_typed(const std::string& line) {
    std::string error;
    if (!lua_->run_string(line, "=console", &error, true) &&
        error.find(kQuitSignal) == std::string::npos && error.find(kRestartSignal) == std::string::npos)
      std::printf("error: %s\n", error.substr(0, error.find('\n')).c_str());
    std::fflush(stdout);
  }

  // New log lines (parameter changes with their time, notes) also on standard output.
  void echo_log() {
    const auto& log = run_->log();
    for (; logged_ < log.size(); ++logged_)
      std::printf("log: t~ = %s: %s\n", short_number(log[logged_].t_tilde).c_str(),
                  log[logged_].text.c_str());
    std::fflush(stdout);
  }

  // Through the console's path: Lua set(), validated by the parameter table, logged.
  void set_parameter(const ParamSpec& spec, double value) {
    const std::string literal = lua_literal(spec, value);
    std::string error;
    if (lua_->run_string("set('" + spec.name + "', " + literal + ")", "=window", &error))
      window_values_[spec.name] = format_param_value(spec, value);
    else
      std::printf("error: %s\n", error.substr(0, error.find('\n')).c_str());
  }

  std::string output_name(const std::string& extension) const {
    char buf[96];
    std::snprintf(buf, sizeof buf, "view_t%s.%s", io::time_label(run_->time()).c_str(), extension.c_str());
    return (std::filesystem::path(o_.out_dir) / buf).string();
  }

  void write_picture(const render::Image& frame) {
    const std::string path = output_name("png");
    try {
      render::write_png(path, frame);
      run_->note("frame written to " + path);
    } catch (const std::exception& e) {
      std::printf("view: %s\n", e.what());
    }
  }

  void snapshot() {
    const std::string path = pending_snapshot_;
    pending_snapshot_.clear();
    if (!run_->has_solver()) return;
    try {
      run_->note("snapshot " + path);
      run_->save_snapshot(path);
    } catch (const std::exception& e) {
      std::printf("view: %s\n", e.what());
    }
  }

  void start_movie() {
    const std::string path = output_name("mp4");
    try {
      movie_ = std::make_unique<render::MovieWriter>(path, o_.width, o_.height, render::MovieOptions{30});
      run_->note("recording a movie to " + path);
    } catch (const std::exception& e) {
      std::printf("view: %s\n", e.what());
    }
  }
  void movie_add(const render::Image& frame) {
    try {
      movie_->add(frame);
    } catch (const std::exception& e) {
      std::printf("view: %s; the movie stops\n", e.what());
      movie_.reset();
    }
  }
  void stop_movie() {
    if (!movie_) return;
    try {
      movie_->finish();
      std::printf("view: wrote a %d-frame movie to %s\n", movie_->frames(), movie_->path().c_str());
    } catch (const std::exception& e) {
      std::printf("view: %s\n", e.what());
    }
    movie_.reset();
  }

  void close_sdl() {
    if (frame_texture_) SDL_DestroyTexture(frame_texture_);
    if (controls_texture_) SDL_DestroyTexture(controls_texture_);
    if (sdl_) SDL_DestroyRenderer(sdl_);
    if (window_) SDL_DestroyWindow(window_);
    frame_texture_ = controls_texture_ = nullptr;
    sdl_ = nullptr;
    window_ = nullptr;
    SDL_Quit();
  }

  ViewOptions o_;
  render::Layout layout_;
  int controls_width_;
  render::Renderer frame_renderer_, controls_renderer_;
  ControlsPanel controls_;
  SDL_Window* window_ = nullptr;
  SDL_Renderer* sdl_ = nullptr;
  SDL_Texture* frame_texture_ = nullptr;
  SDL_Texture* controls_texture_ = nullptr;

  std::unique_ptr<Run> run_;
  std::unique_ptr<LuaSession> lua_;
  ConsoleInput console_;
  std::deque<std::string> waiting_lines_;  // typed, waiting for the view's own loop
  std::map<std::string, std::string> window_values_;  // parameters set in the window
  std::unique_ptr<RunPictures> pictures_;
  render::FrameData shown_data_;  // what the frame on screen was drawn from
  size_t logged_ = 0;

  bool playing_ = true, step_requested_ = false, restart_ = false, quit_ = false;
  bool in_scene_ = false, held_ = false, png_requested_ = false;
  std::string pending_snapshot_, shown_state_;
  std::vector<uint8_t> shown_controls_;  // the control panel's pixels on screen
  double speed_ = 1.0, anchor_wall_ = 0, anchor_time_ = 0, last_present_ = -1;
  Clock::time_point started_;
  std::deque<double> frame_times_;
  long presented_ = 0, drawn_ = 0;  // frames shown; of them with a new state
  std::unique_ptr<render::MovieWriter> movie_;
};
}  // namespace

int show(const ViewOptions& options) {
  View view(options);
  return view.run();
}

}  // namespace adl::window
