// adlayer linear: the layer's linear theory along x (solver/linear, docs/linear.md):
// s(k) of the even (sausage) and odd (kink) modes, frozen flux and with the ambipolar
// drift, with the marginal and the fastest growing k.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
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
std::vector<E> which(const std::string& v, const char* first, E e1, E e2) {
  if (v == "both") return {e1, e2};
  return {v == first ? e1 : e2};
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

struct LinearSpecs {
  std::vector<std::string> sets;
  std::string k, k_units = "zinf", parity = "both", flux = "both";
};

// The parsed options -> the run's arguments (UsageError naming the option).
LinearArgs resolve(const LinearSpecs& s, LinearArgs a) {
  app::apply_sets(s.sets, a.params);
  if (!s.k.empty()) parse_k_range(s.k, a);
  a.k_in_zinf = s.k_units == "zinf";
  a.parities = which(s.parity, "even", linear::Parity::Even, linear::Parity::Odd);
  a.fluxes = which(s.flux, "frozen", linear::Flux::Frozen, linear::Flux::Drift);
  return a;
}

int run_linear(const LinearArgs& a) {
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
app::Runner define_linear(CLI::App& app) {
  auto s = std::make_shared<LinearSpecs>();
  auto a = std::make_shared<LinearArgs>();
  a->options.nz = 100;
  app::add_set_option(app, s->sets);
  app.add_option("--k", s->k, "wavenumbers KMIN:KMAX:N, 0 < KMIN < KMAX, N in 3..2000 points "
                 "(default 0.05:1.6:32)")->type_name("KMIN:KMAX:N");
  app.add_option("--k-units", s->k_units, "unit of k: zinf (1/z_inf, the layer's half-thickness) "
                 "or tilde (1/z~)")->check(app::one_of({"zinf", "tilde"}))->capture_default_str();
  app.add_option("--parity", s->parity, "even (sausage) or odd (kink) modes, or both")
      ->check(app::one_of({"even", "odd", "both"}))->capture_default_str();
  app.add_option("--flux", s->flux, "frozen flux, with the ambipolar drift, or both")
      ->check(app::one_of({"frozen", "drift", "both"}))->capture_default_str();
  app.add_option("--nz", a->options.nz, "grid points across the layer")
      ->check(app::whole_in(16, 4000))->capture_default_str();
  app.add_option("--z-max", a->options.z_max, "the grid's extent in z_inf")
      ->check(app::number_in(2, 40))->capture_default_str();
  app.add_option("--csv", a->csv, "also write the table s(k) as CSV")->type_name("FILE");
  return [s, a](const std::string&) { return run_linear(resolve(*s, *a)); };
}
}  // namespace

ADL_COMMAND("linear",
            "[--set NAME=VALUE]... [--k KMIN:KMAX:N] [--k-units zinf|tilde] "
            "[--parity even|odd|both] [--flux frozen|drift|both] [--nz N] [--z-max Z] [--csv FILE]",
            "linear theory along the layer: growth rate s(k), marginal and fastest k "
            "(docs/linear.md)",
            "  adlayer linear\n"
            "  adlayer linear --k 0.1:2:64 --parity even --flux drift --set alpha0=4 --csv s.csv\n",
            define_linear);
