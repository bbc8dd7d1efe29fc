// The Lua API of the 2D layer: its condensations (solver/sph2d/condensations.hpp) and the
// linear theory's fastest mode for the current parameters (solver/linear/).
#include <cmath>

#include "app/session/lua_access.hpp"
#include "solver/core/params.hpp"
#include "solver/linear/linear_layer.hpp"
#include "solver/sph2d/condensations.hpp"
#include "solver/sph2d/sph2d_solver.hpp"

namespace adl::app {

namespace {

void set_number(lua_State* L, const char* name, double v) {
  lua_pushnumber(L, v);
  lua_setfield(L, -2, name);
}

}  // namespace

int LuaSession::Access::condensations(lua_State* L) {
  return guarded(L, [&] {
    const auto* s = dynamic_cast<const sph2d::Sph2dSolver*>(&self(L).run().solver());
    if (!s) throw ScriptError("condensations: the main solver is not 'sph2d'");
    double threshold = 1.5;
    if (!lua_isnoneornil(L, 1)) {
      threshold = luaL_checknumber(L, 1);
      if (!(threshold > 1.0 && threshold < 1e6))
        throw ScriptError("condensations: threshold must be a number in (1, 1e6), the column "
                          "over its mean");
    }
    const sph2d::CondensationReport r = sph2d::find_condensations(*s, threshold);
    lua_newtable(L);
    lua_pushinteger(L, lua_Integer(r.condensations.size()));
    lua_setfield(L, -2, "count");
    set_number(L, "spacing", r.mean_spacing);
    set_number(L, "contrast", r.max_contrast);
    set_number(L, "t", s->time());
    lua_newtable(L);
    lua_Integer i = 1;
    for (const sph2d::Condensation& c : r.condensations) {
      lua_newtable(L);
      set_number(L, "x", c.x);
      set_number(L, "width", c.width);
      set_number(L, "mass", c.mass);
      set_number(L, "flux", c.flux);
      if (std::isfinite(c.mass_to_flux)) set_number(L, "mass_to_flux", c.mass_to_flux);
      set_number(L, "peak_rho", c.peak_rho);
      set_number(L, "contrast", c.contrast);
      lua_rawseti(L, -2, i++);
    }
    lua_setfield(L, -2, "list");
    return 1;
  });
}

int LuaSession::Access::linear_mode(lua_State* L) {
  return guarded(L, [&] {
    const Params& p = self(L).run().params();
    const linear::LayerModel m = linear::LayerModel::from(p);
    const bool drift = p.boolean("sph_drift") && m.alpha0 > 0;
    const linear::Flux flux = drift ? linear::Flux::Drift : linear::Flux::Frozen;
    const double zi = m.z_inf();
    const linear::Dispersion d =
        linear::dispersion(m, linear::Parity::Even, flux, 0.02 / zi, 2.0 / zi, 40);
    lua_newtable(L);
    set_number(L, "k_fastest", d.k_fastest);
    set_number(L, "k_fastest_zinf", d.k_fastest * zi);
    set_number(L, "lambda_fastest", 2.0 * M_PI / d.k_fastest);
    set_number(L, "lambda_fastest_zinf", 2.0 * M_PI / d.k_fastest / zi);
    set_number(L, "s_fastest", d.s_fastest);
    if (std::isfinite(d.k_marginal)) set_number(L, "k_marginal_zinf", d.k_marginal * zi);
    lua_pushstring(L, drift ? "drift" : "frozen");
    lua_setfield(L, -2, "flux");
    return 1;
  });
}

}  // namespace adl::app
