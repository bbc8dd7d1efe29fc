#pragma once
// The Lua 5.4 scripting API of adlayer (docs/scripting.md): scenes are Lua scripts,
// the console evaluates the same calls line by line. The session's state and its running
// of chunks are in lua_session.cpp, the functions of the API in lua_api.cpp.
#include <memory>
#include <string>
#include <vector>

#include "app/session/run.hpp"
#include "app/session/run_pictures.hpp"

struct lua_State;

namespace adl::app {

// One function of the API: its Lua name, how it is called, its one-line documentation and
// the C function behind it (a closure over the LuaSession).
struct ApiFunction {
  const char* name;
  const char* signature;
  const char* doc;
  int (*function)(lua_State*);
};
// Every function of the API (app/session/lua_api.cpp): registered in each session, listed
// by help(), completed in the console.
const std::vector<ApiFunction>& api_functions();

class LuaSession {
 public:
  // out_dir: where relative output paths of the script go ("" = current folder).
  LuaSession(Run& run, std::string out_dir);
  ~LuaSession();
  LuaSession(const LuaSession&) = delete;
  LuaSession& operator=(const LuaSession&) = delete;

  // Each returns false and sets *error ("file:line: message") on a script error.
  bool run_file(const std::string& path, std::string* error);
  bool run_string(const std::string& code, const std::string& chunk_name, std::string* error,
                  bool print_results = false);

  // The console: is `code` an incomplete chunk (an unfinished `for ... do`), to be continued
  // on the next line? As the lua REPL: not an expression, and its syntax error is at <eof>.
  bool incomplete(const std::string& code) const;
  // The console: a running chunk stops with "interrupted" on Ctrl-C (interrupt.hpp).
  void set_interruptible();

  bool console_requested() const { return console_requested_; }
  void clear_console_request() { console_requested_ = false; }
  // Names that complete `prefix`: API functions and parameter names.
  std::vector<std::string> completions(const std::string& prefix) const;
  // A value from outside the scene (--set, a window control): set in the run and locked, so
  // the scene's own set() of that name is skipped (the command line wins). Throws ParamError
  // for a bad name or value, and for text that is not NAME=VALUE (the one-argument form).
  void set_locked(const std::string& name, const std::string& value);
  void set_locked(const std::string& name_equals_value);

  // For untrusted input (the fuzz target): no os/io/file access, no file-writing API
  // functions, at most `instructions` Lua VM instructions per chunk, no advancing past t_max.
  void sandbox(long instructions, double t_max);
  bool sandboxed() const { return sandbox_; }
  double max_time() const { return t_max_; }

  Run& run() { return run_; }
  std::string output_path(const std::string& name) const;

  // Implementation detail of the C closures.
  struct Access;

 private:
  Run& run_;
  std::string out_dir_;
  lua_State* L_;
  bool console_requested_ = false;
  RunPictures pictures_;
  int movie_callback_ = -1;  // the callback of movie_start's frame interval, or -1
  int follow_callback_ = -1;  // follow()'s sampling callback, or -1
  bool sandbox_ = false;
  double t_max_ = 1e300;
  std::vector<std::string> locked_;
};

}  // namespace adl::app
