// The Lua API's ion follower (the ion-escape debugger, docs/ion-escape.md): follow(id) and
// follow_history([path]).
#include <algorithm>
#include <cstdio>

#include "app/pictures/ion_tracker.hpp"
#include "app/session/lua_access.hpp"
#include "solver/sph/sph_solver.hpp"

namespace adl::app {

namespace {
const sph::SphSolver& sph_of(Run& run, const char* fn) {
  const auto* s = dynamic_cast<const sph::SphSolver*>(&run.solver());
  if (!s)
    throw ScriptError(std::string(fn) + ": the main solver is '" + run.solver().name() +
                      "'; ions are followed in the sph solver (solver('sph'))");
  return *s;
}
}  // namespace

int LuaSession::Access::follow(lua_State* L) {
  return guarded(L, [&] {
    LuaSession& s = self(L);
    long id = -1;
    if (lua_type(L, 1) == LUA_TSTRING && std::string(lua_tostring(L, 1)) == "outermost") {
      // the cloud ion farthest out on the z < 0 side: the first to leave
      const sph::ParticleTable t = sph_of(s.run(), "follow").ion_table();
      double z_min = 0;
      for (size_t k = 0; k < t.z.size(); ++k)
        if (t.flag[k] == int(sph::Flag::Cloud) && t.z[k] < z_min) z_min = t.z[k], id = t.id[k];
    } else if (lua_type(L, 1) == LUA_TNUMBER && lua_isinteger(L, 1) && lua_tointeger(L, 1) >= -1) {
      id = long(lua_tointeger(L, 1));
    } else {
      throw ScriptError("follow: argument 1 must be an ion id (a whole number >= 0; -1 stops) "
                        "or 'outermost'");
    }
    const double every = lua_isnoneornil(L, 2) ? 0.005 : time_arg(L, 2, "follow", "every");
    if (s.follow_callback_ >= 0) s.run().cancel(s.follow_callback_), s.follow_callback_ = -1;
    IonTracker& tracker = s.pictures_.tracker();
    tracker.follow(id);
    if (id < 0) return 0;
    const sph::SphSolver& solver = sph_of(s.run(), "follow");
    s.run().check_interval("follow: every", every, s.run().time());
    bool known = false;
    long lo = -1, hi = -1;
    for (long i : solver.ions().id) {
      known = known || i == id;
      if (i >= 0) lo = lo < 0 ? i : std::min(lo, i), hi = std::max(hi, i);
    }
    for (const auto& e : solver.bared_events()) known = known || e.id == id;
    if (!known)
      throw ScriptError("follow: no ion has id " + std::to_string(id) + " (the ions in the layer "
                        "have ids " + std::to_string(lo) + " to " + std::to_string(hi) +
                        ", escaped ones keep theirs)");
    auto sample = [&s] {
      const sph::SphSolver& now = sph_of(s.run(), "follow");
      IonTracker& t = s.pictures_.tracker();
      t.sample(now);
      for (const auto& m : t.take_messages()) {
        std::printf("%s\n", m.c_str());
        s.run().note(m);
      }
    };
    sample();
    s.follow_callback_ = s.run().every(every, sample);
    lua_pushinteger(L, id);
    return 1;
  });
}

int LuaSession::Access::follow_history(lua_State* L) {
  return guarded(L, [&] {
    LuaSession& s = self(L);
    const IonTracker& t = s.pictures_.tracker();
    if (t.followed() < 0) throw ScriptError("follow_history: no ion is followed; call follow(id) first");
    if (!lua_isnoneornil(L, 1)) {
      no_files(L, "follow_history");
      t.write_history(s.output_path(string_arg(L, 1, "follow_history", "file name")));
    }
    lua_newtable(L);
    lua_Integer row = 1;
    for (const auto& h : t.history()) {
      lua_newtable(L);
      const std::pair<const char*, double> fields[] = {
          {"t", h.t_tilde}, {"z", h.z}, {"B", h.B}, {"vd", h.vd}, {"h", h.h}};
      for (const auto& [k, v] : fields) lua_pushnumber(L, v), lua_setfield(L, -2, k);
      lua_pushstring(L, h.state.c_str());
      lua_setfield(L, -2, "state");
      lua_rawseti(L, -2, row++);
    }
    return 1;
  });
}

}  // namespace adl::app
