#include "app/session/lua_access.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "solver/core/norms.hpp"

namespace adl::app {

int LuaSession::Access::get(lua_State* L) {
  return guarded(L, [&] {
    const std::string name = string_arg(L, 1, "get", "parameter name");
    const ParamSpec* spec = find_param(name);
    if (!spec) self(L).run().params().real(name);  // throws the unknown-name message
    push_value(L, self(L).run().params(), *spec);
    return 1;
  });
}

int LuaSession::Access::set(lua_State* L) {
  return guarded(L, [&] {
    LuaSession& s = self(L);
    const std::string name = string_arg(L, 1, "set", "parameter name");
    std::string value;
    switch (lua_type(L, 2)) {
      case LUA_TNUMBER: {
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.15g", lua_tonumber(L, 2));
        value = buf;
        break;
      }
      case LUA_TBOOLEAN: value = lua_toboolean(L, 2) ? "true" : "false"; break;
      case LUA_TSTRING: value = lua_tostring(L, 2); break;
      default: throw ScriptError("set: value for '" + name + "' must be a number, boolean or string");
    }
    for (const auto& locked : s.locked_)
      if (locked == name) {
        s.run().note("kept --set " + name + " from the command line (scene asked for " + value + ")");
        return 0;
      }
    s.run().set(name, value);
    return 0;
  });
}

int LuaSession::Access::params(lua_State* L) {
  return guarded(L, [&] {
    lua_newtable(L);
    for (const auto& spec : param_table()) {
      push_value(L, self(L).run().params(), spec);
      lua_setfield(L, -2, spec.name.c_str());
    }
    return 1;
  });
}

int LuaSession::Access::changed(lua_State* L) {
  return guarded(L, [&] {
    lua_newtable(L);
    for (const auto& [name, value] : self(L).run().params().changed()) {
      lua_pushstring(L, value.c_str());
      lua_setfield(L, -2, name.c_str());
    }
    return 1;
  });
}

int LuaSession::Access::solver(lua_State* L) {
  return guarded(L, [&] {
    self(L).run().use_solver(string_arg(L, 1, "solver", "solver name"));
    return 0;
  });
}

int LuaSession::Access::solvers(lua_State* L) {
  return guarded(L, [&] {
    lua_newtable(L);
    int i = 1;
    for (const auto& n : solver_names()) {
      lua_pushstring(L, n.c_str());
      lua_rawseti(L, -2, i++);
    }
    return 1;
  });
}

int LuaSession::Access::reference(lua_State* L) {
  return guarded(L, [&] {
    self(L).run().add_reference(string_arg(L, 1, "reference", "solver name"));
    return 0;
  });
}

int LuaSession::Access::time(lua_State* L) {
  return guarded(L, [&] {
    lua_pushnumber(L, self(L).run().time());
    return 1;
  });
}

int LuaSession::Access::time_yr(lua_State* L) {
  return guarded(L, [&] {
    Run& r = self(L).run();
    lua_pushnumber(L, r.time() * r.clock_units().time / si::yr);
    return 1;
  });
}

int LuaSession::Access::advance(lua_State* L) {
  return guarded(L, [&] {
    Run& r = self(L).run();
    const double dt = time_arg(L, 1, "advance", "dt");
    check_time(L, r.time() + dt);
    r.advance_to(r.time() + dt);
    return 0;
  });
}

int LuaSession::Access::advance_to(lua_State* L) {
  return guarded(L, [&] {
    Run& r = self(L).run();
    const double t = time_arg(L, 1, "advance_to", "t");
    check_time(L, t);
    r.advance_to(t);
    return 0;
  });
}

int LuaSession::Access::advance_until(lua_State* L) {
  return guarded(L, [&] {
    Run& r = self(L).run();
    if (lua_type(L, 1) != LUA_TFUNCTION) throw ScriptError("advance_until: argument 1 must be a function");
    const double t_max = time_arg(L, 2, "advance_until", "t_max");
    const double check = time_arg(L, 3, "advance_until", "check_every");
    r.check_interval("advance_until: check_every", check, t_max);
    check_time(L, t_max);
    lua_pushvalue(L, 1);
    const int ref = luaL_ref(L, LUA_REGISTRYINDEX);
    bool held = false;
    try {
      while (true) {
        call_ref(L, ref, 1);
        held = lua_toboolean(L, -1);
        lua_pop(L, 1);
        if (held || r.time() >= t_max) break;
        r.advance_to(std::min(t_max, r.time() + check));
      }
    } catch (...) {
      luaL_unref(L, LUA_REGISTRYINDEX, ref);
      throw;
    }
    luaL_unref(L, LUA_REGISTRYINDEX, ref);
    lua_pushboolean(L, held);
    return 1;
  });
}

int LuaSession::Access::every(lua_State* L) {
  return guarded(L, [&] {
    Run& r = self(L).run();
    const double interval = time_arg(L, 1, "every", "interval");
    if (lua_type(L, 2) != LUA_TFUNCTION) throw ScriptError("every: argument 2 must be a function");
    lua_pushvalue(L, 2);
    const int ref = luaL_ref(L, LUA_REGISTRYINDEX);
    const int id = r.every(interval, [L, ref] { call_ref(L, ref, 0); });
    lua_pushinteger(L, id);
    return 1;
  });
}

int LuaSession::Access::cancel(lua_State* L) {
  return guarded(L, [&] {
    if (lua_type(L, 1) != LUA_TNUMBER) throw ScriptError("cancel: argument 1 must be an id from every()");
    self(L).run().cancel(int(lua_tointeger(L, 1)));
    return 0;
  });
}

int LuaSession::Access::cancel_all(lua_State* L) {
  return guarded(L, [&] {
    self(L).run().cancel_all();
    self(L).movie_callback_ = -1;
    return 0;
  });
}

int LuaSession::Access::profile(lua_State* L) {
  return guarded(L, [&] {
    const Profile p = self(L).run().solver().profile();
    lua_newtable(L);
    lua_pushnumber(L, p.t_tilde);
    lua_setfield(L, -2, "t");
    const std::pair<const char*, const std::vector<double>*> fields[] = {
        {"z", &p.z}, {"sigma", &p.sigma}, {"rho", &p.rho}, {"B", &p.B}, {"vd", &p.vd}, {"v", &p.v}};
    for (const auto& [name, data] : fields) {
      push_array(L, *data);
      lua_setfield(L, -2, name);
    }
    return 1;
  });
}

int LuaSession::Access::diagnostics(lua_State* L) {
  return guarded(L, [&] {
    const Diagnostics d = self(L).run().solver().diagnostics();
    lua_newtable(L);
    lua_pushinteger(L, d.steps);
    lua_setfield(L, -2, "steps");
    lua_pushnumber(L, d.dt);
    lua_setfield(L, -2, "dt");
    lua_pushstring(L, d.limiter.c_str());
    lua_setfield(L, -2, "limiter");
    for (const auto& [k, v] : d.values) {
      lua_pushnumber(L, v);
      lua_setfield(L, -2, k.c_str());
    }
    return 1;
  });
}

int LuaSession::Access::error_norms(lua_State* L) {
  return guarded(L, [&] {
    Run& r = self(L).run();
    const std::string field = string_arg(L, 1, "error_norms", "field name");
    NormWindow w;
    if (lua_type(L, 2) == LUA_TNUMBER) w.z_max = lua_tonumber(L, 2);
    const auto refs = r.references();
    if (refs.empty()) throw ScriptError("error_norms: no reference solver; call reference(\"fd\") first");
    const Profile a = r.solver().profile(), b = refs.front()->profile();
    const std::vector<double> Profile::*member = nullptr;
    if (field == "B") member = &Profile::B;
    else if (field == "rho") member = &Profile::rho;
    else if (field == "vd") member = &Profile::vd, w.parity = Parity::Antisymmetric;
    else throw ScriptError("error_norms: field '" + field + "' unknown; allowed are 'B', 'rho', 'vd'");
    const ErrorNorms n = adl::error_norms(a.z, a.*member, b.z, b.*member, w);
    lua_newtable(L);
    const std::pair<const char*, double> out[] = {
        {"L1", n.L1}, {"L2", n.L2}, {"Linf", n.Linf}, {"L1_rel", n.L1_rel}, {"L2_rel", n.L2_rel}};
    for (const auto& [k, v] : out) {
      lua_pushnumber(L, v);
      lua_setfield(L, -2, k);
    }
    return 1;
  });
}

int LuaSession::Access::log(lua_State* L) {
  return guarded(L, [&] {
    self(L).run().note(string_arg(L, 1, "log", "text"));
    return 0;
  });
}

int LuaSession::Access::history(lua_State* L) {
  return guarded(L, [&] {
    lua_newtable(L);
    int i = 1;
    for (const auto& e : self(L).run().log()) {
      char t[48];
      std::snprintf(t, sizeof t, "t~=%.6g: ", e.t_tilde);
      lua_pushstring(L, (t + e.text).c_str());
      lua_rawseti(L, -2, i++);
    }
    return 1;
  });
}

int LuaSession::Access::console(lua_State* L) {
  return guarded(L, [&] {
    self(L).console_requested_ = true;
    return 0;
  });
}

int LuaSession::Access::help(lua_State* L) {
  return guarded(L, [&] {
    for (const auto& f : api_functions()) std::printf("  %-40s %s\n", f.signature, f.doc);
    std::printf("  parameters: params() or 'adlayer params'\n");
    return 0;
  });
}

const std::vector<ApiFunction>& api_functions() {
  using A = LuaSession::Access;
  static const std::vector<ApiFunction> f = {
      {"get", "get(name)", "value of a parameter (number, boolean or choice string)", A::get},
      {"set", "set(name, value)",
       "set a parameter (validated like --set); takes effect at the next step and is logged", A::set},
      {"params", "params()", "table of all parameters and their current values", A::params},
      {"changed", "changed()", "table of the parameters that differ from the defaults", A::changed},
      {"solver", "solver(name)",
       "start the named solver ('fd', ...) at t~ = 0 with the current parameters", A::solver},
      {"solvers", "solvers()", "list of the solver names this build knows", A::solvers},
      {"reference", "reference(name)",
       "run a reference solver beside the main one (shown on frames, used by error_norms())",
       A::reference},
      {"time", "time()", "current time t~ of the main solver", A::time},
      {"time_yr", "time_yr()", "current time in years", A::time_yr},
      {"advance", "advance(dt)",
       "advance by dt (t~, or a string with 'yr', e.g. '1e4yr')", A::advance},
      {"advance_to", "advance_to(t)",
       "advance to time t (t~, or a string with 'yr')", A::advance_to},
      {"advance_until", "advance_until(fn, t_max, check_every)",
       "advance in steps of check_every until fn() returns true or t_max is reached; returns "
       "whether fn() held", A::advance_until},
      {"every", "every(interval, fn)",
       "call fn() every interval of t~ while advancing; returns an id", A::every},
      {"cancel", "cancel(id)", "remove a callback registered by every()", A::cancel},
      {"cancel_all", "cancel_all()", "remove every callback (solver() does so too)", A::cancel_all},
      {"profile", "profile()",
       "table {t, z, sigma, rho, B, vd, v} of the main solver, tilde units", A::profile},
      {"diagnostics", "diagnostics()",
       "table {steps, dt, limiter, ...} of the main solver", A::diagnostics},
      {"error_norms", "error_norms(field [, z_max])",
       "L1/L2/Linf norms of field ('B', 'rho', 'vd') of the main solver against the first "
       "reference", A::error_norms},
      {"write_profile", "write_profile([path])",
       "write the main solver's profile as CSV (default <solver>_t<T>.csv)", A::write_profile},
      {"snapshot", "snapshot(path)", "write an HDF5 snapshot for an exact restart", A::snapshot},
      {"restore", "restore(path)",
       "continue from an HDF5 snapshot (solver, parameters, log)", A::restore},
      {"frame", "frame([path [, layout]])",
       "draw the main solver (with references and the initial state) to a PNG; default "
       "<solver>_t<T>.png, layout profiles|particles|full", A::frame},
      {"frame_size", "frame_size(width, height)",
       "pixel size of frames and movies (default 1280x720)", A::frame_size},
      {"frame_units", "frame_units('tilde' | 'physical')",
       "axes in tilde units or AU, kg/m^3, nT, km/s", A::frame_units},
      {"movie_start", "movie_start(path [, fps [, layout [, frame_dt]]])",
       "start a movie (ffmpeg); with frame_dt a frame every frame_dt of t~ until movie_stop(), "
       "else add frames with movie_frame()", A::movie_start},
      {"movie_frame", "movie_frame()", "add the current state to the movie", A::movie_frame},
      {"paper_figure", "paper_figure(n, path)",
       "the paper's Fig. n (1, 2 or 3) from the current parameters", A::paper_figure},
      {"movie_stop", "movie_stop()",
       "finish the movie; returns the number of frames", A::movie_stop},
      {"follow", "follow(id | 'outermost' [, every])",
       "follow an ion of the sph run: ringed and labelled on every frame, sampled every "
       "`every` of t~ (default 0.005) and at each frame, state changes printed; returns its "
       "id; follow(-1) stops",
       A::follow},
      {"follow_history", "follow_history([path])",
       "the followed ion's samples {t, z, B, vd, h, state} (tilde units); with path also "
       "written as CSV", A::follow_history},
      {"log", "log(text)",
       "add a line to the run's log (shown on frames, kept in snapshots)", A::log},
      {"history", "history()", "the log as a list of strings", A::history},
      {"console", "console()",
       "hand over to the interactive console when the scene ends", A::console},
      {"condensations", "condensations([threshold])",
       "the 2D layer's condensations: {count, spacing, contrast, t, list = {{x, width, mass, "
       "flux, mass_to_flux, peak_rho, contrast}, ...}} where the column exceeds threshold "
       "(1.5) times its mean; z~, rho~, mass_to_flux against the initial layer's",
       A::condensations},
      {"linear_mode", "linear_mode()",
       "the linear theory's fastest even mode for the current parameters (frozen flux or "
       "drift as sph_drift): {k_fastest, k_fastest_zinf, lambda_fastest, lambda_fastest_zinf, "
       "s_fastest, k_marginal_zinf, flux}, 1/z~, z~, 1/t~", A::linear_mode},
      {"help", "help()", "list these functions", A::help},
  };
  return f;
}

}  // namespace adl::app
