#include "window/view.hpp"

#include <SDL.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <map>
#include <memory>
#include <stdexcept>

#include "app/pictures/profile_frames.hpp"
#include "app/session/lua_session.hpp"
#include "app/session/run_pictures.hpp"
#include "render/frame.hpp"
#include "window/console_input.hpp"
#include "window/controls_panel.hpp"
#include "window/frame_history.hpp"
#include "window/overlay.hpp"
#include "window/screen.hpp"
#include "window/view_keys.hpp"
#include "window/view_outputs.hpp"
#include "window/window_fit.hpp"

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
constexpr int kMovieWidth = 1280, kMovieHeight = 720;
constexpr double kResizeSettle = 0.2;   // s: a resized window is drawn afresh once it settles
constexpr size_t kHistoryFrames = 4096;  // the time slider's frames at most (and the byte budget)
struct ViewSignal : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class View {
 public:
  explicit View(const ViewOptions& o)
      : o_(o),
        layout_(render::parse_layout(o.layout)),
        screen_("adlayer view" + (o.scene.empty() ? "" : "  " + o.scene), o.width, o.height, o.offscreen),
        fit_(o.print_controls),
        controls_(0, 0, 0, o.print_controls, panel_actions()),
        outputs_(o.out_dir, kMovieWidth, kMovieHeight, layout_),
        history_(size_t(o.history_mib * 1048576.0), kHistoryFrames, o.step) {
    playing_ = !o.start_paused;
    speed_ = o.speed;
    physical_ = o.physical;
    large_text_ = o.large_text;
    started_ = Clock::now();
  }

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
        stop_message("the run stopped at " + time_text(run_->time()) + ": " + e.what() +
                     "  (paused; Play tries again, Restart starts afresh)");
        playing_ = false;
      }
      if (restart_) scene_pending = true;
    }
    outputs_.stop_movie();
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
    pictures_->set_physical_units(physical_);
    shown_state_.clear();
    drawn_state_.clear();
    history_.clear();
    replay_ = -1;
    message_.clear();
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
    else if (!ok) stop_message("scene error: " + error + "  (the window goes on; Restart runs the scene again)");
    else std::printf("view: the scene's script ended at t~ = %g; the run goes on live\n", run_->time());
    std::fflush(stdout);
  }

  // A stop or an error: on the terminal and in a banner over the frame, until dismissed.
  void stop_message(const std::string& text) {
    message_ = text;
    std::printf("view: %s\n", text.c_str());
    std::fflush(stdout);
  }
  std::string time_text(double t) const {
    return shown_time(t, run_ ? run_->clock_units() : Params().tilde_units(), physical_);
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
    keep_for_history();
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
      render::write_png(o_.dump_frame, screen_.read_back(fit_.layout().frame));
      std::printf("view: wrote the shown frame to %s\n", o_.dump_frame.c_str());
    }
    if (!o_.dump_headless.empty()) {
      render::RendererOptions options;
      options.text_scale = fit_.frame_text_scale();
      render::Renderer headless(fit_.frame().width(), fit_.frame().height(), options);
      render::write_png(o_.dump_headless, headless.render(shown_data_, layout_));
      std::printf("view: wrote the headless frame to %s\n", o_.dump_headless.c_str());
    }
    print_frame_text(shown_data_);
    std::printf("view: %zu frames kept for the slider, one every %g t~, %.2f MiB\n", history_.size(),
                history_.interval(), history_.bytes() / 1048576.0);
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

  // The layout for the window's size; the renderers drawn afresh once a resize settles.
  void fit() {
    const bool settled = wall_seconds() - resized_at_ >= kResizeSettle;
    if (!fit_.fit(screen_.width(), screen_.height(), !panel_hidden_, large_text_, settled)) return;
    const SDL_Rect& p = fit_.layout().panel;
    controls_.place(p.w, p.h, p.x);
    shown_key_.clear();
    shown_controls_.clear();
    layout_changed_ = true;
  }

  std::vector<Banner> banners() const {
    std::vector<Banner> b;
    if (!message_.empty()) b.push_back({Banner::Kind::Stop, message_});
    if (replay_ >= 0)
      b.push_back({Banner::Kind::Replay,
                   "earlier frame: " + time_text(history_.at(size_t(replay_)).t) + "  (" +
                       std::to_string(replay_ + 1) + " of " + std::to_string(history_.size()) +
                       " kept); the run waits at " + time_text(run_->time()) +
                       ".  Arrows step, End or Play: live"});
    return b;
  }
  // The frame of the running state, built once per state.
  const render::FrameData& live_data() {
    const std::string state = frame_state();
    if (state != shown_state_) {
      shown_data_ = pictures_->build(*run_);
      shown_state_ = state;
    }
    return shown_data_;
  }
  // Each step's frame kept for the time slider, when it is due (FrameHistory's interval).
  void keep_for_history() {
    if (history_.due(run_->time())) history_.offer(run_->time(), live_data());
  }
  const render::FrameData& drawn_data() const {
    return replay_ >= 0 ? history_.at(size_t(replay_)).frame : shown_data_;
  }

  // The frame texture: a new live state is built (and kept for the slider, and recorded);
  // the frame is drawn again when what it shows changed.
  bool draw_frame() {
    if (!run_->has_solver()) return false;
    const std::string state = frame_state();
    if (state != drawn_state_) {
      keep_for_history();  // the first state too
      live_data();
      drawn_state_ = state;
      outputs_.movie_frame(shown_data_);
      ++drawn_;
    }
    const std::vector<Banner> over = banners();
    std::string key = (replay_ >= 0 ? "replay " + std::to_string(replay_) : state);
    for (const auto& b : over) key += "\n" + b.text;
    if (key == shown_key_) return false;
    shown_key_ = key;
    const float width = float(fit_.frame().width());
    const render::Image& frame =
        over.empty() ? fit_.frame().render(drawn_data(), layout_)
                     : fit_.frame().render(drawn_data(), layout_, render::PointerInput{},
                                               [&] { draw_banners(over, width); });
    screen_.set_frame(frame);
    return true;
  }

  // One window update: events, console lines, layout, the control panel, the frame, present.
  void pump() {
    last_present_ = wall_seconds();  // frames are due 1/60 s after the start of the last one
    SDL_Event e;
    bool pressed[3] = {false, false, false};
    bool exposed = presented_ == 0;
    wheel_ = 0;
    while (SDL_PollEvent(&e)) {
      if (e.type == SDL_QUIT) quit_ = true;
      if (e.type == SDL_WINDOWEVENT && e.window.event == SDL_WINDOWEVENT_CLOSE) quit_ = true;
      if (e.type == SDL_WINDOWEVENT && e.window.event == SDL_WINDOWEVENT_EXPOSED) exposed = true;
      if (e.type == SDL_WINDOWEVENT && e.window.event == SDL_WINDOWEVENT_SIZE_CHANGED) {
        resized_at_ = wall_seconds();
        exposed = true;
      }
      if (e.type == SDL_MOUSEBUTTONDOWN && e.button.button >= 1 && e.button.button <= 3)
        pressed[e.button.button == SDL_BUTTON_LEFT ? 0 : e.button.button == SDL_BUTTON_RIGHT ? 1 : 2] = true;
      if (e.type == SDL_MOUSEWHEEL) wheel_ += float(e.wheel.y);
      if (e.type == SDL_KEYDOWN) act(key_action(e.key.keysym.sym));
    }
    console_lines();
    echo_log();
    fit();

    const double now = wall_seconds();
    while (frame_times_.size() > 1 && now - frame_times_.front() > 1.0) frame_times_.pop_front();
    bool changed = exposed || layout_changed_;
    layout_changed_ = false;
    if (fit_.has_panel()) {
      const render::Image& controls =
          fit_.panel().render(render::FrameData{}, render::Layout::Profiles, fit_.panel_pointer(pressed, wheel_),
                                  [this] { controls_.draw(panel_state()); });
      if (controls.rgba != shown_controls_) {
        screen_.set_panel(controls);
        shown_controls_ = controls.rgba;
        changed = true;
      }
    }
    changed = draw_frame() || changed;
    if (png_requested_ && run_->has_solver()) png();
    png_requested_ = false;
    if (snapshot_requested_) outputs_.snapshot(*run_);
    snapshot_requested_ = false;
    if (changed) {  // nothing new: the window keeps its pixels, no copy to the screen
      screen_.present(fit_.layout());
      ++presented_;
      frame_times_.push_back(now);
    }
  }

  // The frame shown, without the banners, at the size shown.
  void png() {
    const double t = replay_ >= 0 ? history_.at(size_t(replay_)).t : run_->time();
    outputs_.png(*run_, t, fit_.frame().render(drawn_data(), layout_));
    shown_key_.clear();  // the renderer's image was overwritten
  }

  void act(KeyAction a) {
    switch (a) {
      case KeyAction::Quit: quit_ = true; break;
      case KeyAction::PlayPause: toggle_play(); break;
      case KeyAction::Forward: replay_ >= 0 ? replay_step(+1) : void(step_requested_ = true); break;
      case KeyAction::Back: replay_step(-1); break;
      case KeyAction::First: replay(0); break;
      case KeyAction::Live: live(); break;
      case KeyAction::Restart: restart_ = true; break;
      case KeyAction::Png: png_requested_ = true; break;
      case KeyAction::LargeText: large_text_ = !large_text_; break;
      case KeyAction::Units: toggle_units(); break;
      case KeyAction::Panel: panel_hidden_ = !panel_hidden_; break;
      case KeyAction::Fullscreen: screen_.toggle_fullscreen(); break;
      case KeyAction::Dismiss: message_.clear(); break;
      case KeyAction::None: break;
    }
  }
  void toggle_play() {
    if (replay_ >= 0) live();
    message_.clear();
    playing_ = !playing_;
    reanchor();
  }
  void toggle_units() {
    physical_ = !physical_;
    pictures_->set_physical_units(physical_);
    shown_state_.clear();  // built again in the other units, and drawn
    drawn_state_.clear();
    shown_key_.clear();
  }
  // The time slider: an earlier frame (the run pauses), one frame back or on, live.
  void replay(size_t i) {
    if (history_.size() == 0) return;
    replay_ = long(std::min(i, history_.size() - 1));
    playing_ = false;
  }
  void replay_step(int d) {
    const long i = history_.step(replay_, d, run_->time());
    i < 0 ? live() : replay(size_t(i));
  }
  void live() { replay_ = -1; }

  // The control panel's view of the window, and what its widgets do here.
  PanelState panel_state() const {
    const double fps = frame_times_.size() > 1
                           ? (frame_times_.size() - 1) / (frame_times_.back() - frame_times_.front())
                           : 0.0;
    return {*run_, fps, playing_, held_, outputs_.recording(), in_scene_, speed_,
            physical_, large_text_, !message_.empty(), history_, replay_};
  }
  PanelActions panel_actions() {
    PanelActions a;
    a.toggle_play = [this] { toggle_play(); };
    a.step = [this] { step_requested_ = true; };
    a.restart = [this] { restart_ = true; };
    a.png = [this] { png_requested_ = true; };
    a.snapshot = [this] { snapshot_requested_ = true; };
    a.toggle_movie = [this] { outputs_.recording() ? outputs_.stop_movie() : outputs_.start_movie(*run_); };
    a.set_speed = [this](double speed) {
      speed_ = speed;
      reanchor();
    };
    a.queue_line = [this](const std::string& line) { waiting_lines_.push_back(line); };
    a.set_parameter = [this](const ParamSpec& spec, double value) { set_parameter(spec, value); };
    a.replay = [this](size_t i) { replay(i); };
    a.live = [this] { live(); };
    a.toggle_units = [this] { toggle_units(); };
    a.toggle_large_text = [this] { large_text_ = !large_text_; };
    a.dismiss = [this] { message_.clear(); };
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
      stop_message("error: " + error.substr(0, error.find('\n')));
    std::fflush(stdout);
  }

  // New log lines (parameter changes with their time, notes) also on standard output.
  void echo_log() {
    const auto& log = run_->log();
    for (; logged_ < log.size(); ++logged_) {
      const double t = log[logged_].t_tilde;
      const std::string when = physical_ ? time_text(t) : "t~ = " + short_number(t);
      std::printf("log: %s: %s\n", when.c_str(), log[logged_].text.c_str());
    }
    std::fflush(stdout);
  }

  // Through the console's path: Lua set(), validated by the parameter table, logged.
  void set_parameter(const ParamSpec& spec, double value) {
    const std::string literal = lua_literal(spec, value);
    std::string error;
    if (lua_->run_string("set('" + spec.name + "', " + literal + ")", "=window", &error))
      window_values_[spec.name] = format_param_value(spec, value);
    else
      stop_message("error: " + error.substr(0, error.find('\n')));
  }

  ViewOptions o_;
  render::Layout layout_;
  Screen screen_;
  WindowFit fit_;
  ControlsPanel controls_;
  ViewOutputs outputs_;
  FrameHistory history_;

  std::unique_ptr<Run> run_;
  std::unique_ptr<LuaSession> lua_;
  ConsoleInput console_;
  std::deque<std::string> waiting_lines_;  // typed, waiting for the view's own loop
  std::map<std::string, std::string> window_values_;  // parameters set in the window
  std::unique_ptr<RunPictures> pictures_;
  render::FrameData shown_data_;  // the live state's frame
  size_t logged_ = 0;
  long replay_ = -1;              // the history frame shown, -1: live
  std::string message_;           // the banner's stop or error message

  bool playing_ = true, step_requested_ = false, restart_ = false, quit_ = false;
  bool in_scene_ = false, held_ = false, png_requested_ = false, snapshot_requested_ = false;
  bool physical_ = false, large_text_ = false, panel_hidden_ = false, layout_changed_ = false;
  std::string shown_state_, drawn_state_, shown_key_;  // of shown_data_, of the drawn live frame
  std::vector<uint8_t> shown_controls_;  // the control panel's pixels on screen
  double speed_ = 1.0, anchor_wall_ = 0, anchor_time_ = 0, last_present_ = -1, resized_at_ = -1;
  float wheel_ = 0;
  Clock::time_point started_;
  std::deque<double> frame_times_;
  long presented_ = 0, drawn_ = 0;  // frames shown; of them with a new state
};
}  // namespace

int show(const ViewOptions& options) {
  View view(options);
  return view.run();
}

}  // namespace adl::window
