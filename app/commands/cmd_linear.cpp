// adlayer linear: the layer's linear theory along x (solver/linear, docs/linear.md):
// s(k) of the even (sausage) and odd (kink) modes, frozen flux and with the ambipolar
// drift, with the marginal and the fastest growing k.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "app/cli.hpp"
#include "app/commands/commands.hpp"
#include "solver/linear/linear_layer.hpp"

namespace {
using namespace adl;
using app::UsageError;

struct LinearArgs {
  Params params;
  double k_min = 0.05, k_max = 1.6;
  int n = 32;
  bool k_in_zinf = true;  // k in units of 1/z_inf (else 1/z~)
  std::vector<linear::Parity> parities{linear::Parity::Even, linear::Parity::Odd};
  std::vector<linear::Flux> fluxes{linear::Flux::Frozen, linear::Flux::Drift};
  linear::LinearOptions options{};
  std::string csv;
};

double parse_number(const std::string& opt, const std::string& text, const std::string& allowed) {
  double v = 0;
  if (!parse_decimal(text, v) || !std::isfinite(v))
    throw UsageError(opt + ": '" + text + "' is not a number; allowed is " + allowed);
  return v;
}

// "KMIN:KMAX:N" with 0 < KMIN < KMAX and 3 <= N <= 2000
void parse_k_range(const std::string& spec, LinearArgs& a) {
  const std::string allowed = "KMIN:KMAX:N with 0 < KMIN < KMAX and N in 3..2000 (e.g. 0.05:1.6:32)";
  const size_t c1 = spec.find(':'), c2 = spec.find(':', c1 == std::string::npos ? c1 : c1 + 1);
  if (c1 == std::string::npos || c2 == std::string::npos)
    throw UsageError("--k: '" + spec + "' is not a range; allowed is " + allowed);
  a.k_min = parse_number("--k", spec.substr(0, c1), allowed);
  a.k_max = parse_number("--k", spec.substr(c1 + 1, c2 - c1 - 1), allowed);
  const double n = parse_number("--k", spec.substr(c2 + 1), allowed);
  if (!(a.k_min > 0) || !(a.k_max > a.k_min) || n != std::floor(n) || n < 3 || n > 2000)
    throw UsageError("--k: '" + spec + "' is not allowed; allowed is " + allowed);
  a.n = int(n);
}

template <class E>
std::vector<E> parse_which(const std::string& opt, const std::string& v, const char* first,
                           E e1, const char* second, E e2) {
  if (v == first) return {e1};
  if (v == second) return {e2};
  if (v == "both") return {e1, e2};
  throw UsageError(opt + ": '" + v + "' is not allowed; allowed are " + first + ", " + second +
                   ", both");
}

LinearArgs parse_args(const std::vector<std::string>& args) {
  LinearArgs a;
  a.options.nz = 100;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& o = args[i];
    const std::string v = app::option_value(args, i);
    if (o == "--set") {
      try {
        a.params.assign(v);
      } catch (const ParamError& e) {
        throw UsageError(std::string("--set: ") + e.what());
      }
    } else if (o == "--k") {
      parse_k_range(v, a);
    } else if (o == "--k-units") {
      if (v != "zinf" && v != "tilde")
        throw UsageError("--k-units: '" + v + "' is not allowed; allowed are zinf, tilde");
      a.k_in_zinf = v == "zinf";
    } else if (o == "--parity") {
      a.parities = parse_which(o, v, "even", linear::Parity::Even, "odd", linear::Parity::Odd);
    } else if (o == "--flux") {
      a.fluxes = parse_which(o, v, "frozen", linear::Flux::Frozen, "drift", linear::Flux::Drift);
    } else if (o == "--nz") {
      const double nz = parse_number(o, v, "a whole number in 16..4000");
      if (nz != std::floor(nz) || nz < 16 || nz > 4000)
        throw UsageError("--nz: '" + v + "' is not allowed; allowed is a whole number in 16..4000");
      a.options.nz = int(nz);
    } else if (o == "--z-max") {
      a.options.z_max = parse_number(o, v, "a number in 2..40 (z_inf)");
      if (a.options.z_max < 2 || a.options.z_max > 40)
        throw UsageError("--z-max: '" + v + "' is not allowed; allowed is a number in 2..40 (z_inf)");
    } else if (o == "--csv") {
      a.csv = v;
    } else {
      throw UsageError("unknown option '" + o + "'");
    }
  }
  return a;
}

const char* name(linear::Parity p) { return p == linear::Parity::Even ? "even" : "odd"; }
const char* name(linear::Flux f) { return f == linear::Flux::Frozen ? "frozen" : "drift"; }

struct Case {
  linear::Flux flux;
  linear::Parity parity;
  linear::Dispersion d;
};

// Im s is shown for the growing modes only (for a stable k the leading mode is a neutral one).
void print_table(const std::vector<Case>& cases, const linear::LayerModel& m, const TildeUnits& u,
                 double growth_floor, FILE* out) {
  const double myr = 1e6 * si::yr;
  std::fprintf(out, "%-6s %-4s %9s %10s %11s %11s %12s %12s %10s\n", "flux", "par", "k_zinf",
               "k_tilde", "lambda_z~", "lambda_AU", "s_1/t~", "s_1/Myr", "Im_s_1/t~");
  for (const Case& c : cases)
    for (size_t i = 0; i < c.d.k.size(); ++i) {
      const double k = c.d.k[i], lambda = 2 * si::pi / k;
      std::fprintf(out, "%-6s %-4s %9.5f %10.6f %11.5g %11.5g %12.6g %12.6g %10.4g\n",
                   name(c.flux), name(c.parity), k * m.z_inf(), k, lambda,
                   lambda * u.length / si::AU, c.d.s[i], c.d.s[i] / u.time * myr,
                   c.d.s[i] > growth_floor ? c.d.frequency[i] : 0.0);
    }
}

void print_summary(const std::vector<Case>& cases, const linear::LayerModel& m,
                   const TildeUnits& u, double growth_floor) {
  const double myr = 1e6 * si::yr;
  for (const Case& c : cases) {
    std::printf("%s %s: ", name(c.flux), name(c.parity));
    if (std::isnan(c.d.k_marginal))
      std::printf("no marginal k in the range; ");
    else
      std::printf("marginal k z_inf = %.6f (k = %.6f /z~, lambda = %.5g AU); ",
                  c.d.k_marginal * m.z_inf(), c.d.k_marginal,
                  2 * si::pi / c.d.k_marginal * u.length / si::AU);
    if (c.d.s_fastest > growth_floor)
      std::printf("fastest k z_inf = %.5f (lambda = %.5g AU), s = %.6g /t~ = %.5g /Myr\n",
                  c.d.k_fastest * m.z_inf(), 2 * si::pi / c.d.k_fastest * u.length / si::AU,
                  c.d.s_fastest, c.d.s_fastest / u.time * myr);
    else
      std::printf("stable in the range (max Re s = %.3g /t~)\n", c.d.s_fastest);
  }
}

void write_csv(const std::string& path, const std::vector<Case>& cases,
               const linear::LayerModel& m, const TildeUnits& u) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error("--csv: cannot write '" + path + "'");
  f << "flux,parity,k_zinf,k_tilde,lambda_tilde,lambda_AU,s_tilde,s_per_Myr,omega_tilde\n";
  for (const Case& c : cases)
    for (size_t i = 0; i < c.d.k.size(); ++i) {
      const double k = c.d.k[i];
      char row[256];
      std::snprintf(row, sizeof row, "%s,%s,%.8g,%.8g,%.8g,%.8g,%.10g,%.10g,%.8g\n",
                    name(c.flux), name(c.parity), k * m.z_inf(), k, 2 * si::pi / k,
                    2 * si::pi / k * u.length / si::AU, c.d.s[i],
                    c.d.s[i] / u.time * 1e6 * si::yr, c.d.frequency[i]);
      f << row;
    }
  if (!f) throw std::runtime_error("--csv: writing '" + path + "' failed");
}

int run_linear(const std::vector<std::string>& args, const std::string&) {
  const LinearArgs a = parse_args(args);
  const linear::LayerModel m = linear::LayerModel::from(a.params);
  const TildeUnits u = a.params.tilde_units();
  const double to_tilde = a.k_in_zinf ? 1.0 / m.z_inf() : 1.0;
  std::printf("# alpha0 = %g, tau = t_dyn/t_AD = %.6g, eps~ = %.4g, z_inf = %g z~ = %.5g AU, "
              "nz = %d, lid at %g z_inf; t~ = %.5g yr\n",
              m.alpha0, m.tau, m.eps, m.z_inf(), m.z_inf() * u.length / si::AU, a.options.nz,
              a.options.z_max, u.time / si::yr);
  if (m.alpha0 == 0) std::printf("# alpha0 = 0: no field, frozen and drift are the same\n");
  std::vector<Case> cases;
  for (linear::Flux f : a.fluxes)
    for (linear::Parity p : a.parities)
      cases.push_back({f, p, linear::dispersion(m, p, f, a.k_min * to_tilde, a.k_max * to_tilde,
                                                a.n, a.options)});
  print_table(cases, m, u, a.options.growth_floor, stdout);
  print_summary(cases, m, u, a.options.growth_floor);
  if (!a.csv.empty()) write_csv(a.csv, cases, m, u);
  return 0;
}
}  // namespace

ADL_COMMAND("linear",
            "[--set NAME=VALUE]... [--k KMIN:KMAX:N] [--k-units zinf|tilde] "
            "[--parity even|odd|both] [--flux frozen|drift|both] [--nz N] [--z-max Z] [--csv FILE]",
            "linear theory along the layer: growth rate s(k), marginal and fastest k "
            "(k in 1/z_inf by default, 0.05:1.6:32; nz 100)",
            run_linear);
