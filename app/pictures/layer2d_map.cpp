#include "app/pictures/layer2d_map.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "render/colormap.hpp"
#include "solver/physics/layer.hpp"
#include "solver/sph2d/layer_maps.hpp"
#include "solver/sph2d/sph2d_solver.hpp"

namespace adl::app {
namespace {

using sph2d::MapQuantity;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kArrowCellPixels = 40.0;  // one arrow per cell of about this size

// How a quantity is drawn: its title, unit conversion, scale and colour map.
struct Look {
  std::string name, title;  // "neutral density", "ρ̃" or "ρ (kg/m^3)"
  double factor = 1.0;      // tilde -> as drawn
  bool log = false, signed_values = false;
  std::string colour_map;
};

Look look_of(MapQuantity q, bool physical, const TildeUnits& u) {
  switch (q) {
    case MapQuantity::Density:
      return {"neutral density", physical ? "ρ (kg/m^3)" : "ρ̃", physical ? u.density : 1.0, true, false, "viridis"};
    case MapQuantity::Field:
      return {"magnetic field", physical ? "B (nT)" : "B̃", physical ? u.B * 1e9 : 1.0, false, false, "inferno"};
    case MapQuantity::Drift:
      return {"drift speed", physical ? "|v_d| (km/s)" : "|ṽ_d|", physical ? u.vd / 1e3 : 1.0, true, false, "cividis"};
    case MapQuantity::IonFraction:
      return {"ion fraction", "ρ_i / ρ_n", 1.0, true, false, "cividis"};
    case MapQuantity::Speed:
      return {"neutral speed", physical ? "|v| (km/s)" : "|ṽ| (z̃ / t̃)", physical ? u.velocity / 1e3 : 1.0, false, false, "inferno"};
    case MapQuantity::VelocityX:
      return {"neutral velocity along x", physical ? "v_x (km/s)" : "ṽ_x (z̃ / t̃)", physical ? u.velocity / 1e3 : 1.0, false, true, "rdbu"};
    case MapQuantity::VelocityZ:
      return {"neutral velocity along z", physical ? "v_z (km/s)" : "ṽ_z (z̃ / t̃)", physical ? u.velocity / 1e3 : 1.0, false, true, "rdbu"};
  }
  return {};
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

// The quantity along a 1D profile (tilde units), NaN where it has none.
double profile_value(MapQuantity q, const Profile& p, size_t i, double eps, double xi_factor) {
  switch (q) {
    case MapQuantity::Density: return p.rho[i];
    case MapQuantity::Field: return p.B[i];
    case MapQuantity::Drift: return i < p.vd.size() ? std::abs(p.vd[i]) : kNaN;
    case MapQuantity::IonFraction:
      return p.rho[i] > 0 ? xi_factor * layer::drift_denominator(p.rho[i], eps) / p.rho[i] : kNaN;
    case MapQuantity::Speed: return i < p.v.size() ? std::abs(p.v[i]) : kNaN;
    case MapQuantity::VelocityX: return 0.0;
    case MapQuantity::VelocityZ: return i < p.v.size() ? p.v[i] : kNaN;
  }
  return kNaN;
}

// A 1D profile (z >= 0) as a curve over both halves of the layer, z in plot units.
render::Series profile_series(MapQuantity q, const Profile& p, double eps, double xi_factor,
                              const Look& look, double z_scale) {
  render::Series s;
  for (int side : {-1, 1})
    for (size_t k = 0; k < p.size(); ++k) {
      const size_t i = side < 0 ? p.size() - 1 - k : k;
      double v = profile_value(q, p, i, eps, xi_factor);
      if (q == MapQuantity::VelocityZ && side < 0) v = -v;  // outward in the profile
      s.x.push_back(v * look.factor);
      s.y.push_back(side * p.z[i] * z_scale);
    }
  return s;
}

// The equilibrium of eqs. (20)-(21) as a profile on z~ in [0, z_max].
Profile equilibrium(double alpha0, double eps, double z_max) {
  Profile p;
  for (int k = 0; k <= 200; ++k) {
    const double z = z_max * k / 200.0;
    p.z.push_back(z);
    p.rho.push_back(layer::initial_rho(z, alpha0));
    p.B.push_back(layer::initial_B(z, alpha0));
    p.vd.push_back(layer::initial_vd(z, alpha0, eps));
    p.v.push_back(0.0);
  }
  return p;
}

// Beside the map: the x-average of its rows against the 1D equilibrium and the references.
void add_side_profile(render::ScalarMap& m, MapQuantity q, const Look& look,
                      const sph2d::Sph2dConfig& c, const Layer2dReferences& refs,
                      double xi_factor, double z_scale) {
  const bool of_ions = q == MapQuantity::Field || q == MapQuantity::Drift || q == MapQuantity::IonFraction;
  render::Series mean{"2D, mean over x", render::SeriesStyle::Line,
                      of_ions ? render::palette::ion : render::palette::neutral, 2.0f, {}, {}, {}};
  for (int j = 0; j < m.nz; ++j) {
    double sum = 0;
    int count = 0;
    for (int i = 0; i < m.nx; ++i) {
      const double v = m.values[size_t(j) * m.nx + i];
      if (std::isfinite(v)) sum += v, ++count;
    }
    if (count == m.nx) {
      mean.x.push_back(sum / count);
      mean.y.push_back(m.z1 - (j + 0.5) * (m.z1 - m.z0) / m.nz);
    }
  }
  m.profile.series.clear();
  const Profile eq = equilibrium(c.alpha0, c.eps, c.z_edge);
  render::Series initial = profile_series(q, eq, c.eps, xi_factor, look, z_scale);
  initial.label = "1D equilibrium, t̃ = 0";
  initial.style = render::SeriesStyle::Dashed;
  initial.color = render::palette::initial;
  initial.width = 1.5f;
  m.profile.series.push_back(initial);
  for (size_t k = 0; k < refs.size(); ++k) {
    render::Series r = profile_series(q, refs[k].second, c.eps, xi_factor, look, z_scale);
    r.label = refs[k].first;
    r.color = render::palette::reference_shade(k);
    r.width = 1.5f;
    m.profile.series.push_back(r);
  }
  m.profile.series.push_back(mean);
}

// Particles over the map, in the 1D palette.
void add_particles(render::ScalarMap& m, const sph2d::Sph2dSolver& s, const std::string& overlay,
                   double z_scale) {
  const auto& N = s.neutrals();
  const auto& I = s.ions();
  if (overlay == "particles" || overlay == "neutrals") {
    render::MapPoints p{"neutrals", render::palette::neutral, {}, {}, N.size() < 20000 ? 2 : 1};
    for (size_t a = 0; a < N.size(); ++a) p.x.push_back(N.x[a] * z_scale), p.z.push_back(N.z[a] * z_scale);
    m.points.push_back(std::move(p));
  }
  if (overlay == "particles" || overlay == "ions") {
    render::MapPoints p{"ions", render::palette::ion, {}, {}, I.size() < 20000 ? 2 : 1};
    for (size_t a = 0; a < I.size(); ++a) p.x.push_back(I.x[a] * z_scale), p.z.push_back(I.z[a] * z_scale);
    m.points.push_back(std::move(p));
  }
}

// One arrow per cell of about kArrowCellPixels: the cell averages of the velocity or drift.
void add_arrows(render::ScalarMap& m, const sph2d::LayerMapInput& in, const Layer2dMapOptions& o,
                const TildeUnits& u, const sph2d::Sph2dConfig& c, double z_scale) {
  const double z_half = sph2d::layer_map_half_height(c);
  const bool drift = o.arrows == "drift";
  const int ax = std::max(1, int(m.nx / kArrowCellPixels)), az = std::max(1, int(m.nz / kArrowCellPixels));
  const sph2d::PixelGrid cells = sph2d::layer_pixel_grid(c.lx, z_half, ax, az);
  const sph2d::VectorMap v = sph2d::layer_vector_map(
      in, drift ? sph2d::ArrowField::Drift : sph2d::ArrowField::Velocity, cells);
  const double to_unit = drift ? (o.physical ? u.vd / 1e3 : 1.0) : (o.physical ? u.velocity / 1e3 : 1.0);
  // one cell's length is the 90th percentile of the speeds; the longest are capped there
  std::vector<double> speeds;
  for (size_t k = 0; k < v.ux.size(); ++k)
    if (std::isfinite(v.ux[k])) speeds.push_back(std::hypot(v.ux[k], v.uz[k]) * to_unit);
  std::sort(speeds.begin(), speeds.end());
  const double typical = speeds.empty() ? 0.0 : speeds[size_t(0.9 * (speeds.size() - 1))];
  const double cell_px = std::min(double(m.nx) / ax, double(m.nz) / az);
  m.arrows.pixels_per_unit = typical > 0 ? 0.9 * cell_px / typical : 1.0;
  m.arrows.max_pixels = 0.9 * cell_px;
  m.arrows.label = std::string(drift ? "drift" : "velocity") + ", one cell = " + number(typical) +
                   (drift ? (o.physical ? " km/s" : " ṽ_d") : (o.physical ? " km/s" : " z̃/t̃")) +
                   " (longer ones capped)";
  for (int j = 0; j < az; ++j)
    for (int i = 0; i < ax; ++i) {
      const size_t k = size_t(j) * ax + i;
      const double ux = v.ux[k] * to_unit, uz = v.uz[k] * to_unit;
      // the tail half the drawn length back, so that the arrow centres on its cell
      const double speed = std::hypot(ux, uz);
      const double back = speed > 0 ? 0.5 * std::min(speed * m.arrows.pixels_per_unit, m.arrows.max_pixels) / speed : 0.0;
      m.arrows.x.push_back(cells.x_centre(i) * z_scale - back * ux * (m.x1 - m.x0) / m.nx);
      m.arrows.z.push_back(cells.z_centre(j) * z_scale - back * uz * (m.z1 - m.z0) / m.nz);
      m.arrows.ux.push_back(ux);
      m.arrows.uz.push_back(uz);
    }
}

}  // namespace

const std::vector<std::string>& layer2d_overlays() {
  static const std::vector<std::string> v = {"none", "particles", "ions", "neutrals"};
  return v;
}
const std::vector<std::string>& layer2d_arrow_fields() {
  static const std::vector<std::string> v = {"none", "velocity", "drift"};
  return v;
}

void check_layer2d_map_options(const Layer2dMapOptions& o) {
  sph2d::parse_map_quantity(o.quantity);
  if (!o.colour_map.empty()) render::colour_map(o.colour_map);
  auto one_of = [](const std::string& what, const std::string& v, const std::vector<std::string>& allowed) {
    if (std::find(allowed.begin(), allowed.end(), v) != allowed.end()) return;
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
    throw std::invalid_argument(what + " '" + v + "' is not known; allowed are " + list);
  };
  one_of("map overlay", o.overlay, layer2d_overlays());
  one_of("map arrows", o.arrows, layer2d_arrow_fields());
  if (std::isfinite(o.min) && std::isfinite(o.max) && !(o.max > o.min))
    throw std::invalid_argument("map range: the maximum must exceed the minimum");
}

Layer2dMapOptions parse_layer2d_map_spec(const std::string& spec) {
  Layer2dMapOptions o;
  if (spec.rfind("map:", 0) != 0) {
    const auto& layouts = render::layout_names();
    if (!spec.empty() && std::find(layouts.begin(), layouts.end(), spec) == layouts.end())
      throw std::invalid_argument("layout '" + spec + "' of a 2D layer's picture is not known; give "
                                  "map:QUANTITY[:OVERLAY[:ARROWS[:COLORMAP]]], e.g. map:B:ions:drift");
    return o;
  }
  std::vector<std::string> parts;
  size_t at = 4;
  while (true) {
    const size_t colon = spec.find(':', at);
    parts.push_back(spec.substr(at, colon == std::string::npos ? std::string::npos : colon - at));
    if (colon == std::string::npos) break;
    at = colon + 1;
  }
  if (parts.size() > 4)
    throw std::invalid_argument("map '" + spec + "': at most map:QUANTITY:OVERLAY:ARROWS:COLORMAP");
  std::string* fields[4] = {&o.quantity, &o.overlay, &o.arrows, &o.colour_map};
  for (size_t k = 0; k < parts.size(); ++k)
    if (!parts[k].empty()) *fields[k] = parts[k];
  check_layer2d_map_options(o);
  return o;
}

render::ScalarMap layer2d_scalar_map(const sph2d::Sph2dSolver& s, const Params& params,
                                     const Layer2dMapOptions& o, const Layer2dReferences& refs,
                                     const render::Fonts& f, int width, int height) {
  check_layer2d_map_options(o);
  const MapQuantity q = sph2d::parse_map_quantity(o.quantity);
  const sph2d::Sph2dConfig& c = s.config();
  const TildeUnits u = params.tilde_units();
  const Look look = look_of(q, o.physical, u);
  // plot coordinates: z_inf units, or AU
  const double z_scale = o.physical ? u.length / si::AU : 1.0 / c.z_inf;
  const std::string unit = o.physical ? " (AU)" : " / z_∞";
  render::ScalarMap m;
  m.x_title = "x" + unit;
  m.z_title = "z" + unit;
  m.colour_map = o.colour_map.empty() ? look.colour_map : o.colour_map;
  m.bar.title = look.title;
  m.bar.log = look.log;
  m.bar.min = o.min, m.bar.max = o.max;
  char title[160];
  std::snprintf(title, sizeof title, "sph2d   t̃ = %.4g   %s   %zu neutrals + %zu ions", s.time(),
                look.name.c_str(), s.neutrals().size(), s.ions().size());
  m.title = title;
  const double z_half = sph2d::layer_map_half_height(c);
  m.x0 = 0, m.x1 = c.lx * z_scale, m.z0 = -z_half * z_scale, m.z1 = z_half * z_scale;
  // the profile panel (its series decide whether there is one) and then the map's pixels
  m.profile.x.title = look.title + ", mean over x";
  m.profile.x.log = look.log;
  m.profile.legend = render::Corner::BottomRight;  // the profiles are small near the layer's edges
  m.profile.series.push_back({});  // placeholder: laid out with a panel
  const render::ScalarMapGeometry g0 = render::scalar_map_geometry(m, width, height, f);
  m.nx = std::max(1, int(g0.map.width()));
  m.nz = std::max(1, int(g0.map.height()));
  const double xi_factor = params.real("ion_c") / std::sqrt(u.density);
  const sph2d::LayerMapInput in{&s.neutrals(), &s.ions(), c.tau, xi_factor, o.threads};
  m.values = sph2d::layer_map(in, q, sph2d::layer_pixel_grid(c.lx, z_half, m.nx, m.nz));
  for (double& v : m.values) v *= look.factor;
  if (look.signed_values && (std::isnan(o.min) || std::isnan(o.max))) {  // symmetric about 0
    double a = 0;
    for (double v : m.values)
      if (std::isfinite(v)) a = std::max(a, std::abs(v));
    if (a == 0) a = 1;
    m.bar.min = -a, m.bar.max = a;
  }
  if (look.log && std::isnan(o.min)) {  // at most three decades below the largest value
    double lo = 0, hi = 0;
    render::colour_range(m, lo, hi);
    m.bar.min = std::max(lo, hi * 1e-3);
  }
  {
    double lo = 0, hi = 0;
    render::colour_range(m, lo, hi);
    m.profile.x.min = lo, m.profile.x.max = hi;  // the bar's range
  }
  add_side_profile(m, q, look, c, refs, xi_factor, z_scale);
  add_particles(m, s, o.overlay, z_scale);
  if (o.arrows != "none") add_arrows(m, in, o, u, c, z_scale);
  return m;
}

render::Image layer2d_map_picture(render::Renderer& r, const sph2d::Sph2dSolver& s,
                                  const Params& params, const Layer2dMapOptions& o,
                                  const Layer2dReferences& refs) {
  const render::ScalarMap m = layer2d_scalar_map(s, params, o, refs, r.fonts(), r.width(), r.height());
  return render::render_scalar_map(r, m);
}

}  // namespace adl::app
