// adlayer run SCENE.lua: a scene run headlessly. adlayer console [SCENE.lua]: the
// interactive Lua console (readline: history, completion of functions and parameters).
#include <readline/history.h>
#include <readline/readline.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>

#include "app/cli.hpp"
#include "app/commands/commands.hpp"
#include "app/session/lua_session.hpp"

namespace {
using namespace adl;
using namespace adl::app;

struct SceneOptions {
  std::string scene;
  std::string out_dir;
  std::string restart;
  bool quiet = false;
  std::vector<std::string> sets;
};

SceneOptions parse_scene_options(const std::vector<std::string>& args, bool scene_required) {
  SceneOptions o;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&] { return option_value(args, i); };
    if (a == "--set") o.sets.push_back(value());
    else if (a == "--out") o.out_dir = value();
    else if (a == "--restart") o.restart = value();
    else if (a == "--quiet") o.quiet = true;
    else if (!a.empty() && a[0] == '-') throw UsageError("unknown option '" + a + "'");
    else if (o.scene.empty()) o.scene = a;
    else throw UsageError("only one scene file may be given, got '" + o.scene + "' and '" + a + "'");
  }
  if (scene_required && o.scene.empty()) throw UsageError("a scene file SCENE.lua is required");
  if (!o.scene.empty() && !std::filesystem::exists(o.scene))
    throw UsageError("scene file '" + o.scene + "' does not exist (scenes are in scenes/)");
  return o;
}

// The Run with the command line's --set applied (validated) and locked against the scene.
void apply_sets(const SceneOptions& o, LuaSession& lua) {
  for (const auto& nv : o.sets) {
    try {
      lua.set_locked(nv);
    } catch (const ParamError& e) {
      throw UsageError(std::string("--set: ") + e.what());
    }
  }
}

LuaSession* g_session = nullptr;  // for readline's completion callback

char* completion_generator(const char* text, int state) {
  static std::vector<std::string> matches;
  static size_t next;
  if (state == 0) {
    matches = g_session ? g_session->completions(text) : std::vector<std::string>{};
    next = 0;
  }
  return next < matches.size() ? strdup(matches[next++].c_str()) : nullptr;
}

char** complete(const char* text, int, int) {
  rl_attempted_completion_over = 1;
  return rl_completion_matches(text, completion_generator);
}

// Reads lines until EOF or quit(); errors are printed and the console goes on.
void console_loop(LuaSession& lua) {
  const bool tty = isatty(STDIN_FILENO);
  g_session = &lua;
  rl_attempted_completion_function = complete;
  rl_basic_word_break_characters = const_cast<char*>(" \t\n\"'(),=");
  if (tty) std::printf("adlayer console: Lua 5.4; help() lists the functions, Ctrl-D quits\n");
  std::string line;
  while (true) {
    if (tty) {
      char* raw = readline("adlayer> ");
      if (!raw) break;
      line = raw;
      std::free(raw);
      if (!line.empty()) add_history(line.c_str());
    } else if (!std::getline(std::cin, line)) {
      break;
    }
    if (line == "quit" || line == "exit" || line == "quit()") break;
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    std::string error;
    if (!lua.run_string(line, "=console", &error, true))  // first line: the message, no traceback
      std::printf("error: %s\n", error.substr(0, error.find('\n')).c_str());
    std::fflush(stdout);
  }
  g_session = nullptr;
}

int run_scene(const std::vector<std::string>& args, const std::string& command_line) {
  const SceneOptions o = parse_scene_options(args, true);
  if (!o.out_dir.empty()) prepare_out_dir(o.out_dir);
  Run run(Params(), o.scene);
  run.command_line = command_line;
  run.out_dir = o.out_dir;
  run.quiet = o.quiet;
  if (!o.restart.empty()) run.restart_from(o.restart);
  LuaSession lua(run, o.out_dir);
  apply_sets(o, lua);
  std::string error;
  if (!lua.run_file(o.scene, &error)) {
    std::fprintf(stderr, "adlayer run: scene error: %s\n", error.c_str());
    return 1;
  }
  if (lua.console_requested() && isatty(STDIN_FILENO)) console_loop(lua);
  return 0;
}

int run_console(const std::vector<std::string>& args, const std::string& command_line) {
  const SceneOptions o = parse_scene_options(args, false);
  if (!o.out_dir.empty()) prepare_out_dir(o.out_dir);
  Run run(Params(), o.scene);
  run.command_line = command_line;
  run.out_dir = o.out_dir;
  if (!o.restart.empty()) run.restart_from(o.restart);
  LuaSession lua(run, o.out_dir);
  apply_sets(o, lua);
  if (!o.scene.empty()) {
    std::string error;
    if (!lua.run_file(o.scene, &error)) std::printf("scene error: %s\n(the console goes on)\n", error.c_str());
  }
  console_loop(lua);
  return 0;
}
}  // namespace

ADL_COMMAND("run", "SCENE.lua [--set NAME=VALUE]... [--out DIR] [--restart SNAPSHOT.h5] [--quiet]",
            "run a Lua scene headlessly (docs/scripting.md); exits non-zero on a script error",
            run_scene);
ADL_COMMAND("console", "[SCENE.lua] [--set NAME=VALUE]... [--out DIR] [--restart SNAPSHOT.h5]",
            "interactive Lua console (readline), optionally after running a scene", run_console);
