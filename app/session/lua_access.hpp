#pragma once
// The C functions of the Lua API (lua_api.cpp: parameters, solvers, time, callbacks and
// state; lua_api_output.cpp: files and pictures) and the helpers they share. Internal to
// app/session.
#include <lua.hpp>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/cli.hpp"
#include "app/session/lua_session.hpp"

namespace adl::app {

// A Lua-side failure carried through C++ frames as an exception (never longjmp through them).
struct ScriptError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct LuaSession::Access {
  static LuaSession& self(lua_State* L) {
    return *static_cast<LuaSession*>(lua_touserdata(L, lua_upvalueindex(1)));
  }
  static std::string string_arg(lua_State* L, int i, const char* fn, const char* what) {
    if (lua_type(L, i) != LUA_TSTRING)
      throw ScriptError(std::string(fn) + ": argument " + std::to_string(i) + " (" + what +
                        ") must be a string");
    return lua_tostring(L, i);
  }
  // A time argument: a t~ number or a string with 'yr'; NaN, infinite and negative times
  // are refused naming the function and the argument (docs/scripting.md, "Time arguments").
  static double time_arg(lua_State* L, int i, const char* fn, const char* arg) {
    const std::string what = std::string(fn) + ": " + arg;
    if (lua_type(L, i) == LUA_TNUMBER) {
      const double t = lua_tonumber(L, i);
      try {
        Run::check_time_value(what, t);
      } catch (const std::exception& e) {
        throw ScriptError(e.what());
      }
      return t;
    }
    if (lua_type(L, i) == LUA_TSTRING) {
      try {
        return parse_time(lua_tostring(L, i), self(L).run().clock_units(), what);
      } catch (const std::exception& e) {
        throw ScriptError(e.what());
      }
    }
    throw ScriptError(std::string(fn) + ": argument " + std::to_string(i) + " (" + arg +
                      ") must be a time (t~ number or a string such as '5.65e4yr')");
  }
  static void check_time(lua_State* L, double t) {
    if (t > self(L).t_max_)
      throw ScriptError("advancing to t~ = " + std::to_string(t) + " is beyond this session's limit of " +
                        std::to_string(self(L).t_max_));
  }
  static void no_files(lua_State* L, const char* fn) {
    if (self(L).sandbox_) throw ScriptError(std::string(fn) + " is disabled in the sandbox");
  }
  static void push_value(lua_State* L, const Params& p, const ParamSpec& spec) {
    switch (spec.kind) {
      case ParamKind::Boolean: lua_pushboolean(L, p.boolean(spec.name)); break;
      case ParamKind::Choice: lua_pushstring(L, p.choice(spec.name).c_str()); break;
      case ParamKind::Integer: lua_pushinteger(L, p.integer(spec.name)); break;
      default: lua_pushnumber(L, p.real(spec.name));
    }
  }
  static void push_array(lua_State* L, const std::vector<double>& v) {
    lua_createtable(L, int(v.size()), 0);
    for (size_t i = 0; i < v.size(); ++i) {
      lua_pushnumber(L, v[i]);
      lua_rawseti(L, -2, lua_Integer(i + 1));
    }
  }
  // Calls a Lua function kept in the registry; a Lua error becomes a ScriptError.
  static bool call_ref(lua_State* L, int ref, int nresults) {
    lua_rawgeti(L, LUA_REGISTRYINDEX, ref);
    if (lua_pcall(L, 0, nresults, 0) != LUA_OK) {
      std::string msg = lua_tostring(L, -1) ? lua_tostring(L, -1) : "error in callback";
      lua_pop(L, 1);
      throw ScriptError(msg);
    }
    return true;
  }

  // Runs body; a C++ exception becomes a Lua error raised after every C++ object is gone.
  template <class Body>
  static int guarded(lua_State* L, Body&& body) {
    {
      try {
        return body();
      } catch (const std::exception& e) {
        lua_pushstring(L, e.what());
      }
    }
    return lua_error(L);
  }

  // the functions of the API
  static int get(lua_State* L);
  static int set(lua_State* L);
  static int params(lua_State* L);
  static int changed(lua_State* L);
  static int solver(lua_State* L);
  static int solvers(lua_State* L);
  static int reference(lua_State* L);
  static int time(lua_State* L);
  static int time_yr(lua_State* L);
  static int advance(lua_State* L);
  static int advance_to(lua_State* L);
  static int advance_until(lua_State* L);
  static int every(lua_State* L);
  static int cancel(lua_State* L);
  static int cancel_all(lua_State* L);
  static int profile(lua_State* L);
  static int diagnostics(lua_State* L);
  static int error_norms(lua_State* L);
  static int write_profile(lua_State* L);
  static int snapshot(lua_State* L);
  static int restore(lua_State* L);
  static int frame(lua_State* L);
  static int frame_size(lua_State* L);
  static int frame_units(lua_State* L);
  static int movie_start(lua_State* L);
  static int paper_figure(lua_State* L);
  static int movie_frame(lua_State* L);
  static int movie_stop(lua_State* L);
  static int follow(lua_State* L);          // lua_api_follow.cpp
  static int follow_history(lua_State* L);  // lua_api_follow.cpp
  static int log(lua_State* L);
  static int history(lua_State* L);
  static int console(lua_State* L);
  static int help(lua_State* L);
  static int condensations(lua_State* L);  // lua_api_layer2d.cpp
  static int linear_mode(lua_State* L);
};

}  // namespace adl::app
