#pragma once
// The window's keys (docs/window.md, "Controls").
#include <SDL.h>

namespace adl::window {

enum class KeyAction {
  None, Quit, PlayPause, Forward, Back, First, Live, Restart, Png, LargeText, Units, Panel,
  Fullscreen, Dismiss
};

inline KeyAction key_action(SDL_Keycode k) {
  switch (k) {
    case SDLK_ESCAPE: case SDLK_q: return KeyAction::Quit;
    case SDLK_SPACE: return KeyAction::PlayPause;
    case SDLK_PERIOD: case SDLK_RIGHT: return KeyAction::Forward;  // a step, or the next frame kept
    case SDLK_COMMA: case SDLK_LEFT: return KeyAction::Back;       // the frame kept before
    case SDLK_HOME: return KeyAction::First;
    case SDLK_END: case SDLK_l: return KeyAction::Live;
    case SDLK_r: return KeyAction::Restart;
    case SDLK_p: return KeyAction::Png;
    case SDLK_t: return KeyAction::LargeText;
    case SDLK_u: return KeyAction::Units;
    case SDLK_h: case SDLK_TAB: return KeyAction::Panel;
    case SDLK_f: case SDLK_F11: return KeyAction::Fullscreen;
    case SDLK_RETURN: case SDLK_KP_ENTER: return KeyAction::Dismiss;
    default: return KeyAction::None;
  }
}

}  // namespace adl::window
