// The Lua API's files and pictures: profiles, snapshots, frames, movies, the paper's figures.
#include <cstdio>
#include <filesystem>
#include <string>

#include "app/session/lua_access.hpp"
#include "solver/io/csv.hpp"

namespace adl::app {

int LuaSession::Access::write_profile(lua_State* L) {
  return guarded(L, [&] {
    no_files(L, "write_profile");
    LuaSession& s = self(L);
    Solver& sv = s.run().solver();
    std::string name = lua_type(L, 1) == LUA_TSTRING
                           ? lua_tostring(L, 1)
                           : sv.name() + "_t" + io::time_label(sv.time()) + ".csv";
    const std::string path = s.output_path(name);
    io::write_profile_csv(path, sv.profile(), s.run().clock_units());  // the run's clock
    lua_pushstring(L, path.c_str());
    return 1;
  });
}

int LuaSession::Access::snapshot(lua_State* L) {
  return guarded(L, [&] {
    no_files(L, "snapshot");
    LuaSession& s = self(L);
    const std::string path = s.output_path(string_arg(L, 1, "snapshot", "file name"));
    s.run().save_snapshot(path);
    s.run().note("snapshot " + path);
    lua_pushstring(L, path.c_str());
    return 1;
  });
}

int LuaSession::Access::restore(lua_State* L) {
  return guarded(L, [&] {
    no_files(L, "restore");
    LuaSession& s = self(L);
    std::string path = string_arg(L, 1, "restore", "file name");
    if (!std::filesystem::exists(path)) path = s.output_path(path);
    s.run().load_snapshot(path);
    return 0;
  });
}

int LuaSession::Access::frame(lua_State* L) {
  return guarded(L, [&] {
    no_files(L, "frame");
    LuaSession& s = self(L);
    Solver& sv = s.run().solver();
    const std::string name = lua_type(L, 1) == LUA_TSTRING
                                 ? lua_tostring(L, 1)
                                 : sv.name() + "_t" + io::time_label(sv.time()) + ".png";
    const std::string layout = lua_type(L, 2) == LUA_TSTRING ? lua_tostring(L, 2) : "profiles";
    const std::string path = s.output_path(name);
    s.pictures_.frame(s.run(), path, layout);
    lua_pushstring(L, path.c_str());
    return 1;
  });
}

int LuaSession::Access::frame_size(lua_State* L) {
  return guarded(L, [&] {
    if (lua_type(L, 1) != LUA_TNUMBER || lua_type(L, 2) != LUA_TNUMBER)
      throw ScriptError("frame_size: width and height must be numbers");
    // checked as numbers: a cast to int first would turn 2^40 into 0 and 100.5 into 0
    const double w = lua_tonumber(L, 1), h = lua_tonumber(L, 2);
    if (!(w >= 16 && w <= 8192 && h >= 16 && h <= 8192) || w != std::floor(w) || h != std::floor(h)) {
      char buf[160];
      std::snprintf(buf, sizeof buf,
                    "frame_size: %.17g x %.17g is not allowed; width and height are whole "
                    "numbers of pixels in [16, 8192]", w, h);
      throw ScriptError(buf);
    }
    self(L).pictures_.set_size(int(w), int(h));
    return 0;
  });
}

int LuaSession::Access::frame_units(lua_State* L) {
  return guarded(L, [&] {
    const std::string u = string_arg(L, 1, "frame_units", "'tilde' or 'physical'");
    if (u != "tilde" && u != "physical")
      throw ScriptError("frame_units: '" + u + "' is not allowed; allowed are 'tilde', 'physical'");
    self(L).pictures_.set_physical_units(u == "physical");
    return 0;
  });
}

int LuaSession::Access::movie_start(lua_State* L) {
  return guarded(L, [&] {
    no_files(L, "movie_start");
    LuaSession& s = self(L);
    const std::string path = s.output_path(string_arg(L, 1, "movie_start", "file name"));
    const int fps = lua_type(L, 2) == LUA_TNUMBER ? int(lua_tointeger(L, 2)) : render::MovieOptions{}.fps;
    const std::string layout = lua_type(L, 3) == LUA_TSTRING ? lua_tostring(L, 3) : "profiles";
    const bool timed = !lua_isnoneornil(L, 4);
    const double frame_dt = timed ? time_arg(L, 4, "movie_start", "frame_dt") : 0.0;
    if (timed) s.run().check_interval("movie_start: frame_dt", frame_dt, s.run().time());
    s.pictures_.movie_start(path, fps, layout);
    s.run().note("movie " + path + " started");
    if (timed) {  // a frame now and every frame_dt of t~ after it, until movie_stop()
      const double now = s.run().time();
      if (s.run().has_solver()) s.pictures_.movie_frame(s.run());
      s.movie_callback_ = s.run().every(frame_dt, [&s] { s.pictures_.movie_frame(s.run()); },
                                        Run::Owner::Scene, now + frame_dt);
    }
    return 0;
  });
}

int LuaSession::Access::paper_figure(lua_State* L) {
  return guarded(L, [&] {
    no_files(L, "paper_figure");
    LuaSession& s = self(L);
    if (lua_type(L, 1) != LUA_TNUMBER) throw ScriptError("paper_figure: argument 1 must be 1 or 2");
    const std::string path = s.output_path(string_arg(L, 2, "paper_figure", "file name"));
    s.pictures_.paper_figure(int(lua_tointeger(L, 1)), s.run(), path);
    lua_pushstring(L, path.c_str());
    return 1;
  });
}

int LuaSession::Access::movie_frame(lua_State* L) {
  return guarded(L, [&] {
    self(L).pictures_.movie_frame(self(L).run());
    return 0;
  });
}

int LuaSession::Access::movie_stop(lua_State* L) {
  return guarded(L, [&] {
    LuaSession& s = self(L);
    if (s.movie_callback_ >= 0) s.run().cancel(s.movie_callback_);
    s.movie_callback_ = -1;
    lua_pushinteger(L, s.pictures_.movie_stop());
    return 1;
  });
}

}  // namespace adl::app
