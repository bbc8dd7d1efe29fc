#pragma once
// Ctrl-C in the console: the SIGINT handler requests an interrupt; a running advance stops
// between two steps (Run::advance_to) and a running Lua chunk at its next instruction count
// check (LuaSession::set_interruptible), with the state as it is.
#include <stdexcept>

namespace adl::app {

void request_interrupt();  // async-signal-safe
bool interrupt_requested();
void clear_interrupt();

struct Interrupted : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace adl::app
