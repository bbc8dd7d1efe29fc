// Maps of the 2D layer's fields (layer_maps.hpp).
#include "solver/sph2d/layer_maps.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "solver/sph2d/sph2d_config.hpp"

namespace adl::sph2d {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// sum V a W / sum V W where the volumes cover the pixel, NaN elsewhere.
std::vector<double> normalised(const KernelSources& s, const PixelGrid& g, int threads) {
  std::vector<double> cover(g.size(), 0.0), sum(g.size(), 0.0);
  splat_kernels(s, g, cover.data(), sum.data(), threads);
  for (size_t p = 0; p < sum.size(); ++p) sum[p] = cover[p] >= kMinCover ? sum[p] / cover[p] : kNaN;
  return sum;
}

KernelSources ion_sources(const Ions2d& i, const std::vector<double>& volume,
                          const std::vector<double>* value) {
  return {i.x.data(), i.z.data(), i.h.data(), volume.data(), value ? value->data() : nullptr,
          i.size()};
}

std::vector<double> ion_volumes(const Ions2d& i) {
  std::vector<double> v(i.size(), 0.0);
  for (size_t a = 0; a < i.size(); ++a) v[a] = i.B[a] > 0.0 ? i.flux[a] / i.B[a] : 0.0;
  return v;
}

std::vector<double> neutral_volumes(const Neutrals2d& n) {
  std::vector<double> v(n.size(), 0.0);
  for (size_t a = 0; a < n.size(); ++a) v[a] = n.rho[a] > 0.0 ? n.m[a] / n.rho[a] : 0.0;
  return v;
}

void require_input(const LayerMapInput& in) {
  if (!in.neutrals || !in.ions) throw std::invalid_argument("layer_map: no particles given");
}

}  // namespace

const std::vector<std::string>& map_quantity_names() {
  static const std::vector<std::string> names = {"density", "B", "drift", "ion_fraction", "speed", "vx", "vz"};
  return names;
}

const std::string& map_quantity_name(MapQuantity q) { return map_quantity_names()[size_t(q)]; }

MapQuantity parse_map_quantity(const std::string& name) {
  const auto& names = map_quantity_names();
  for (size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return MapQuantity(i);
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  throw std::invalid_argument("map quantity '" + name + "' is not known; allowed are " + list +
                              " (T needs the energy equation, which the 2D solver does not have yet)");
}

PixelGrid layer_pixel_grid(double lx, double z_half, int nx, int nz) {
  PixelGrid g;
  g.nx = nx, g.nz = nz;
  g.x0 = 0.0, g.x1 = lx;
  g.z0 = -z_half, g.z1 = z_half;
  g.periodic_x = true;
  return g;
}

double layer_map_half_height(const Sph2dConfig& c) { return 1.25 * c.z_edge; }

std::vector<double> layer_map(const LayerMapInput& in, MapQuantity q, const PixelGrid& g) {
  require_input(in);
  const Neutrals2d& n = *in.neutrals;
  const Ions2d& i = *in.ions;
  switch (q) {
    case MapQuantity::Density: {
      std::vector<double> rho(g.size(), 0.0);
      splat_kernels({n.x.data(), n.z.data(), n.h.data(), n.m.data(), nullptr, n.size()}, g,
                    rho.data(), nullptr, in.threads);
      return rho;
    }
    case MapQuantity::Field: {
      std::vector<double> B(g.size(), 0.0);
      splat_kernels({i.x.data(), i.z.data(), i.h.data(), i.flux.data(), nullptr, i.size()}, g,
                    B.data(), nullptr, in.threads);
      return B;
    }
    case MapQuantity::Drift: {
      std::vector<double> vd(i.size());
      for (size_t a = 0; a < i.size(); ++a) vd[a] = 2.0 / in.tau * std::hypot(i.vdx[a], i.vdz[a]);
      const auto vol = ion_volumes(i);
      return normalised(ion_sources(i, vol, &vd), g, in.threads);
    }
    case MapQuantity::IonFraction: {
      std::vector<double> xi(i.size());
      for (size_t a = 0; a < i.size(); ++a)
        xi[a] = i.rho_n[a] > 0.0 ? in.ion_fraction_factor * i.rho_i[a] / i.rho_n[a] : 0.0;
      const auto vol = ion_volumes(i);
      return normalised(ion_sources(i, vol, &xi), g, in.threads);
    }
    case MapQuantity::Speed:
    case MapQuantity::VelocityX:
    case MapQuantity::VelocityZ: {
      std::vector<double> v(n.size());
      for (size_t a = 0; a < n.size(); ++a)
        v[a] = (q == MapQuantity::Speed       ? std::hypot(n.vx[a], n.vz[a])
                : q == MapQuantity::VelocityX ? n.vx[a]
                                              : n.vz[a]) / in.tau;
      const auto vol = neutral_volumes(n);
      return normalised({n.x.data(), n.z.data(), n.h.data(), vol.data(), v.data(), n.size()}, g,
                        in.threads);
    }
  }
  throw std::invalid_argument("layer_map: unknown quantity");
}

VectorMap layer_vector_map(const LayerMapInput& in, ArrowField f, const PixelGrid& g) {
  require_input(in);
  VectorMap m;
  if (f == ArrowField::Velocity) {
    const Neutrals2d& n = *in.neutrals;
    const auto vol = neutral_volumes(n);
    std::vector<double> ux(n.size()), uz(n.size());
    for (size_t a = 0; a < n.size(); ++a) ux[a] = n.vx[a] / in.tau, uz[a] = n.vz[a] / in.tau;
    m.ux = normalised({n.x.data(), n.z.data(), n.h.data(), vol.data(), ux.data(), n.size()}, g, in.threads);
    m.uz = normalised({n.x.data(), n.z.data(), n.h.data(), vol.data(), uz.data(), n.size()}, g, in.threads);
  } else {
    const Ions2d& i = *in.ions;
    const auto vol = ion_volumes(i);
    std::vector<double> ux(i.size()), uz(i.size());
    for (size_t a = 0; a < i.size(); ++a) ux[a] = 2.0 / in.tau * i.vdx[a], uz[a] = 2.0 / in.tau * i.vdz[a];
    m.ux = normalised(ion_sources(i, vol, &ux), g, in.threads);
    m.uz = normalised(ion_sources(i, vol, &uz), g, in.threads);
  }
  return m;
}

}  // namespace adl::sph2d
