// adlayer run SCENE.lua: a scene run headlessly. adlayer console [SCENE.lua]: the
// interactive Lua console (readline: history kept between sessions, completion of functions
// and parameters, continuation lines, Ctrl-C interrupts a run).
#include <readline/history.h>
#include <readline/readline.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <memory>

#include "app/cli.hpp"
#include "app/commands/commands.hpp"
#include "app/session/interrupt.hpp"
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

}  // namespace

// A scene by its path, or by its name in the scenes/ folder (of the working folder, or the
// shipped one next to the program's build folder), with or without ".lua".
std::string adl::app::find_scene(const std::string& name) {
  namespace fs = std::filesystem;
  if (fs::exists(name)) return name;
  std::vector<fs::path> folders{"scenes"};
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) folders.push_back(exe.parent_path().parent_path() / "scenes");
  for (const fs::path& folder : folders)
    for (const std::string& file : {name, name + ".lua"})
      if (fs::path(file).is_relative() && fs::exists(folder / file)) return (folder / file).string();
  throw UsageError("scene file '" + name + "' does not exist (here or in scenes/; `ls scenes` lists "
                   "the shipped ones)");
}

namespace {
using namespace adl;
using namespace adl::app;

// The scene's options; `run` also takes --quiet.
void add_scene_options(CLI::App& app, SceneOptions& o, bool is_run) {
  app.add_option("scene", o.scene, "a Lua scene: a path, or a name in scenes/ (e.g. fig3)")
      ->type_name("SCENE.lua");
  add_set_option(app, o.sets)->description("set a parameter before the scene runs; locked: the "
                                           "scene's own set() of it is ignored (repeatable)");
  app.add_option("--out", o.out_dir, "folder for the scene's files (frame(), snapshot(), ...)")
      ->type_name("DIR");
  app.add_option("--restart", o.restart, "start from a snapshot written by a scene's snapshot() "
                 "(docs/file-format.md)")->type_name("SNAPSHOT.h5");
  if (is_run) app.add_flag("--quiet", o.quiet, "no progress line on stderr");
}

// After parsing: the scene found (required for `run`).
void resolve_scene(SceneOptions& o, bool scene_required) {
  if (scene_required && o.scene.empty()) throw UsageError("a scene file SCENE.lua is required");
  if (!o.scene.empty()) o.scene = find_scene(o.scene);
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

volatile std::sig_atomic_t g_at_prompt = 0, g_line_cancelled = 0;

// Ctrl-C: at the prompt it drops the line and an unfinished chunk (as a shell does); during a
// running chunk it interrupts it between two steps, the state kept (interrupt.hpp).
void on_sigint(int) {
  if (!g_at_prompt) {
    request_interrupt();
    return;
  }
  g_line_cancelled = 1;
  rl_replace_line("", 0);
  rl_crlf();
  rl_set_prompt("adlayer> ");
  rl_on_new_line();
  rl_redisplay();
}

// The console's history, kept between sessions: $ADLAYER_HISTORY or ~/.adlayer_history.
std::string history_file() {
  if (const char* f = std::getenv("ADLAYER_HISTORY")) return f;
  if (const char* home = std::getenv("HOME")) return std::string(home) + "/.adlayer_history";
  return "";
}

// One line of input: readline on a terminal (prompt, history, completion), else stdin.
bool read_line(bool tty, const char* prompt, std::string& line) {
  if (!tty) return bool(std::getline(std::cin, line));
  g_at_prompt = 1;
  char* raw = readline(prompt);
  g_at_prompt = 0;
  if (!raw) return false;
  line = raw;
  std::free(raw);
  return true;
}

// Reads chunks until EOF or quit(); an incomplete chunk (an open `for ... do`) continues on
// the next line; errors are printed and the console goes on.
void console_loop(LuaSession& lua) {
  const bool tty = isatty(STDIN_FILENO);
  g_session = &lua;
  rl_attempted_completion_function = complete;
  rl_basic_word_break_characters = const_cast<char*>(" \t\n\"'(),=");
  rl_catch_signals = 0;
  const std::string history = tty ? history_file() : "";
  if (!history.empty() && read_history(history.c_str()) != 0) write_history(history.c_str());
  struct sigaction action {}, previous {};
  action.sa_handler = on_sigint;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, &previous);
  lua.set_interruptible();
  if (tty)
    std::printf("adlayer console: Lua 5.4; help() lists the functions, Ctrl-C interrupts a run, "
                "Ctrl-D quits\n");
  std::string line, chunk;
  while (read_line(tty, chunk.empty() ? "adlayer> " : ">> ", line)) {
    if (g_line_cancelled) chunk.clear(), g_line_cancelled = 0;
    if (chunk.empty() && (line == "quit" || line == "exit" || line == "quit()")) break;
    chunk += (chunk.empty() ? "" : "\n") + line;
    if (chunk.find_first_not_of(" \t\n") == std::string::npos) {
      chunk.clear();
      continue;
    }
    if (lua.incomplete(chunk)) continue;
    if (tty) {
      add_history(chunk.c_str());
      if (!history.empty()) append_history(1, history.c_str());
    }
    clear_interrupt();
    std::string error;
    if (!lua.run_string(chunk, "=console", &error, true)) {  // the message, no traceback
      const std::string first = error.substr(0, error.find('\n'));
      const size_t at = first.find("interrupted");
      if (at != std::string::npos) std::printf("%s\n", first.substr(at).c_str());
      else std::printf("error: %s\n", first.c_str());
    }
    chunk.clear();
    std::fflush(stdout);
  }
  if (!history.empty()) history_truncate_file(history.c_str(), 1000);
  sigaction(SIGINT, &previous, nullptr);
  g_session = nullptr;
}

int run_scene(SceneOptions& o, const std::string& command_line) {
  resolve_scene(o, true);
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

int run_console(SceneOptions& o, const std::string& command_line) {
  resolve_scene(o, false);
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
Runner define_run(CLI::App& app) {
  auto o = std::make_shared<SceneOptions>();
  add_scene_options(app, *o, true);
  return [o](const std::string& command_line) { return run_scene(*o, command_line); };
}

Runner define_console(CLI::App& app) {
  auto o = std::make_shared<SceneOptions>();
  add_scene_options(app, *o, false);
  return [o](const std::string& command_line) { return run_console(*o, command_line); };
}
}  // namespace

ADL_COMMAND("run", "SCENE.lua [--set NAME=VALUE]... [--out DIR] [--restart SNAPSHOT.h5] [--quiet]",
            "run a Lua scene headlessly (docs/scripting.md); exits non-zero on a script error",
            "  adlayer run scenes/fig3.lua --out out/figures\n"
            "  adlayer run fig2 --set alpha0=4 --out out/a4\n",
            define_run);
ADL_COMMAND("console", "[SCENE.lua] [--set NAME=VALUE]... [--out DIR] [--restart SNAPSHOT.h5]",
            "interactive Lua console (readline), optionally after running a scene",
            "  adlayer console                      # then help()\n"
            "  adlayer console fig2 --out out/console\n",
            define_console);
