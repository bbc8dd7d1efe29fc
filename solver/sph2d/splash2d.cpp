// The 2D layer's particles and map settings for splash (splash2d.hpp).
#include "solver/sph2d/splash2d.hpp"

#include <cstdio>

#include "solver/io/atomic_file.hpp"

namespace adl::sph2d {
namespace {

void row(std::string& out, double x, double z, double h, double m, double rho) {
  // splash's csv reader cuts a field at 15 characters (3.0000000000e-01 reads as 3.0):
  // 9 digits, "-2.33215958e-02"
  char buf[160];
  std::snprintf(buf, sizeof buf, "%.8e,%.8e,%.8e,%.8e,%.8e\n", x, z, h, m, rho);
  out += buf;
}

// The particles, with the periodic copies of those within 2h of either x edge.
std::string table(const std::vector<double>& x, const std::vector<double>& z,
                  const std::vector<double>& h, const std::vector<double>& m,
                  const std::vector<double>& rho, double lx, double t, const char* what) {
  char head[200];
  std::snprintf(head, sizeof head, "# %.10e t~ (adlayer sph2d %s; tilde units; periodic copies "
                "added beyond x = 0 and L_x = %.10g)\nx,y,h,m,rho\n", t, what, lx);
  std::string out = head;
  for (size_t a = 0; a < x.size(); ++a) {
    row(out, x[a], z[a], h[a], m[a], rho[a]);
    if (x[a] < 2.0 * h[a]) row(out, x[a] + lx, z[a], h[a], m[a], rho[a]);
    if (x[a] > lx - 2.0 * h[a]) row(out, x[a] - lx, z[a], h[a], m[a], rho[a]);
  }
  return out;
}

}  // namespace

void write_splash_layer(const std::string& dir, const std::string& prefix, const Neutrals2d& n,
                        const Ions2d& i, double lx, double t_tilde) {
  io::write_file_atomically(dir + "/" + prefix + "neutrals.csv",
                            table(n.x, n.z, n.h, n.m, n.rho, lx, t_tilde, "neutrals: m, rho"));
  io::write_file_atomically(dir + "/" + prefix + "ions.csv",
                            table(i.x, i.z, i.h, i.flux, i.B, lx, t_tilde, "ions: m = flux, rho = B~"));
}

void write_splash_map_settings(const std::string& dir, double lx, double z_half, int npix,
                               bool exact) {
  char limits[400];
  std::snprintf(limits, sizeof limits, "%.10e %.10e\n%.10e %.10e\n0 0\n0 0\n0 0\n", 0.0, lx,
                -z_half, z_half);
  io::write_file_atomically(dir + "/splash.limits", std::string(limits));
  // the namelist groups in splash's order (it reads them in turn, each may be partial)
  char defaults[600];
  std::snprintf(defaults, sizeof defaults,
                "&dataopts\n/\n&plotopts\n/\n&pageopts\n iadapt = F,\n iplotlegend = F,\n/\n"
                "&renderopts\n npix = %d,\n icolours = 2,\n inormalise_interpolations = F,\n"
                " exact_rendering = %s,\n/\n", npix, exact ? "T" : "F");
  io::write_file_atomically(dir + "/splash.defaults", std::string(defaults));
}

}  // namespace adl::sph2d
