#include "app/session/lua_session.hpp"

#include <lua.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string_view>

#include "app/session/interrupt.hpp"

namespace adl::app {

LuaSession::LuaSession(Run& run, std::string out_dir)
    : run_(run), out_dir_(std::move(out_dir)), L_(luaL_newstate()) {
  if (!L_) throw std::runtime_error("cannot create a Lua state (out of memory)");
  luaL_openlibs(L_);
  for (const ApiFunction& f : api_functions()) {
    lua_pushlightuserdata(L_, this);
    lua_pushcclosure(L_, f.function, 1);
    lua_setglobal(L_, f.name);
  }
}

LuaSession::~LuaSession() { lua_close(L_); }

namespace {
void instruction_limit_hook(lua_State* L, lua_Debug*) {
  luaL_error(L, "instruction limit of the sandbox reached");
}
}  // namespace

void LuaSession::sandbox(long instructions, double t_max) {
  sandbox_ = true;
  t_max_ = t_max;
  for (const char* g : {"os", "io", "require", "dofile", "loadfile", "package", "debug", "collectgarbage"}) {
    lua_pushnil(L_);
    lua_setglobal(L_, g);
  }
  lua_sethook(L_, instruction_limit_hook, LUA_MASKCOUNT, int(std::min<long>(instructions, 1L << 30)));
}

namespace {
void interrupt_hook(lua_State* L, lua_Debug*) {
  if (!interrupt_requested()) return;
  clear_interrupt();
  luaL_error(L, "interrupted (the state is kept)");
}
}  // namespace

void LuaSession::set_interruptible() {
  if (!sandbox_) lua_sethook(L_, interrupt_hook, LUA_MASKCOUNT, 100000);
}

bool LuaSession::incomplete(const std::string& code) const {
  const std::string expr = "return " + code;  // an expression is complete (lua.c's order)
  const int as_expression = luaL_loadbuffer(L_, expr.data(), expr.size(), "=console");
  lua_pop(L_, 1);
  if (as_expression == LUA_OK) return false;
  const int status = luaL_loadbuffer(L_, code.data(), code.size(), "=console");
  bool open = false;
  if (status == LUA_ERRSYNTAX) {
    size_t n = 0;
    const char* msg = lua_tolstring(L_, -1, &n);
    const std::string_view eof = "<eof>";
    open = msg && n >= eof.size() && std::string_view(msg + n - eof.size()) == eof;
  }
  lua_pop(L_, 1);
  return open;
}

void LuaSession::set_locked(const std::string& name, const std::string& value) {
  run_.set(name, value);
  locked_.push_back(name);
}

void LuaSession::set_locked(const std::string& nv) {
  const size_t eq = nv.find('=');
  if (eq == std::string::npos || eq == 0) throw ParamError("expected NAME=VALUE, got '" + nv + "'");
  set_locked(nv.substr(0, eq), nv.substr(eq + 1));
}

std::string LuaSession::output_path(const std::string& name) const {
  if (out_dir_.empty() || std::filesystem::path(name).is_absolute()) return name;
  return (std::filesystem::path(out_dir_) / name).string();
}

namespace {
int traceback(lua_State* L) {
  const char* msg = lua_tostring(L, 1);
  luaL_traceback(L, L, msg ? msg : "error", 1);
  return 1;
}
bool finish(lua_State* L, int status, std::string* error, int base) {
  if (status == LUA_OK) return true;
  if (error) *error = lua_tostring(L, -1) ? lua_tostring(L, -1) : "unknown Lua error";
  lua_settop(L, base);
  return false;
}
}  // namespace

namespace {
// A value as the console shows it: integral numbers as integers (a count is 34, not 34.0),
// tables with their contents (a sequence as its values; otherwise keys sorted), nested
// tables two levels deep, at most 40 entries.
std::string console_text(lua_State* L, int index, int depth) {
  index = lua_absindex(L, index);
  if (lua_type(L, index) == LUA_TNUMBER && !lua_isinteger(L, index)) {
    const double v = lua_tonumber(L, index);
    char buf[40];
    if (std::isfinite(v) && v == std::floor(v) && std::fabs(v) < 1e15)
      std::snprintf(buf, sizeof buf, "%.0f", v);
    else
      std::snprintf(buf, sizeof buf, "%.14g", v);
    return buf;
  }
  if (lua_type(L, index) == LUA_TSTRING && depth > 0)
    return std::string("\"") + lua_tostring(L, index) + "\"";
  if (lua_type(L, index) != LUA_TTABLE || depth >= 2) {
    std::string text = luaL_tolstring(L, index, nullptr);
    lua_pop(L, 1);
    return text;
  }
  struct Entry {
    bool numeric;
    double number;
    std::string key, value;
    bool operator<(const Entry& o) const {
      if (numeric != o.numeric) return numeric;
      return numeric ? number < o.number : key < o.key;
    }
  };
  std::vector<Entry> entries;
  lua_pushnil(L);
  while (lua_next(L, index) != 0) {
    Entry e{lua_type(L, -2) == LUA_TNUMBER, 0.0, {}, console_text(L, -1, depth + 1)};
    if (e.numeric) e.number = lua_tonumber(L, -2), e.key = "[" + console_text(L, -2, depth + 1) + "]";
    else e.key = lua_type(L, -2) == LUA_TSTRING ? lua_tostring(L, -2) : "[" + console_text(L, -2, depth + 1) + "]";
    entries.push_back(std::move(e));
    lua_pop(L, 1);
  }
  std::sort(entries.begin(), entries.end());
  const bool sequence = lua_rawlen(L, index) == entries.size();
  std::string out = "{";
  for (size_t k = 0; k < entries.size() && k < 40; ++k)
    out += (k ? ", " : "") + (sequence ? entries[k].value : entries[k].key + " = " + entries[k].value);
  if (entries.size() > 40) out += ", ... (" + std::to_string(entries.size()) + " entries)";
  return out + "}";
}
}  // namespace

bool LuaSession::run_file(const std::string& path, std::string* error) {
  const int base = lua_gettop(L_);
  lua_pushcfunction(L_, traceback);
  int status = luaL_loadfile(L_, path.c_str());
  if (status == LUA_OK) status = lua_pcall(L_, 0, 0, base + 1);
  const bool ok = finish(L_, status, error, base);
  lua_settop(L_, base);
  return ok;
}

bool LuaSession::run_string(const std::string& code, const std::string& chunk_name,
                            std::string* error, bool print_results) {
  const int base = lua_gettop(L_);
  lua_pushcfunction(L_, traceback);
  int status = LUA_ERRSYNTAX;
  if (print_results) {  // console: try it as an expression first, like the lua REPL
    const std::string expr = "return " + code;
    status = luaL_loadbuffer(L_, expr.data(), expr.size(), chunk_name.c_str());
    if (status != LUA_OK) lua_pop(L_, 1);
  }
  if (status != LUA_OK) status = luaL_loadbuffer(L_, code.data(), code.size(), chunk_name.c_str());
  if (status == LUA_OK) status = lua_pcall(L_, 0, LUA_MULTRET, base + 1);
  if (status == LUA_OK && print_results) {
    for (int i = base + 2; i <= lua_gettop(L_); ++i)
      std::printf("%s%s", i > base + 2 ? "\t" : "", console_text(L_, i, 0).c_str());
    if (lua_gettop(L_) > base + 1) std::printf("\n");
  }
  const bool ok = finish(L_, status, error, base);
  lua_settop(L_, base);
  return ok;
}

std::vector<std::string> LuaSession::completions(const std::string& prefix) const {
  std::vector<std::string> out;
  for (const auto& f : api_functions())
    if (std::string(f.name).rfind(prefix, 0) == 0) out.push_back(f.name);
  for (const auto& p : param_table())
    if (p.name.rfind(prefix, 0) == 0) out.push_back(p.name);
  return out;
}

}  // namespace adl::app
