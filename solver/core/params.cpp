#include "solver/core/params.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace adl {
namespace {

using K = ParamKind;

std::vector<ParamSpec> build_table() {
  std::vector<ParamSpec> t = {
      // --- the layer (paper section 2; physics.md) ---------------------------
      {"rho0", "kg/m^3", K::Real, 1.7e-14, 1e-20, 1e-8,
       "central neutral density of the initial layer, eq. (20)", "layer"},
      {"sound_speed", "m/s", K::Real, 300.0, 10.0, 1e5,
       "isothermal sound speed a of the neutrals (p = a^2 rho)", "layer"},
      {"alpha0", "1", K::Real, 1.0, 0.0, 100.0,
       "initial ratio of magnetic to gas pressure B^2/(2 mu0 p), constant in the layer", "layer"},
      ParamSpec{"gamma_ad", "m^3/(kg s)", K::Real, 3.5e10, 1e6, 1e14,
                "ion-neutral collision drag coefficient gamma_AD, eq. (1)", "layer"}
          .mid_run_in({"sph"}),  // fd, grid: it sets their time unit
      ParamSpec{"ion_c", "kg^(1/2)/m^(3/2)", K::Real, 7.5e-15, 1e-20, 1e-10,
                "C of the ion density law rho_i = C (rho^(1/2) + C' rho^(-2)), eq. (2)", "layer"}
          .mid_run_in({"sph"}),
      ParamSpec{"ion_c_prime", "kg^(5/2)/m^(15/2)", K::Real, 4e-44, 0.0, 1e-30,
                "C' of the ion density law, eq. (2); 0 lets flux leave through the surface",
                "layer"}
          .mid_run_in({"fd", "grid", "sph"}),
      {"mu_neutral", "m_H", K::Real, 2.3, 1.0, 100.0,
       "mean molecular mass of the neutrals", "layer"},
      {"mu_ion", "m_H", K::Real, 30.0, 1.0, 1000.0, "mean molecular mass of the ions", "layer"},
  };
  // Each module owns its section of the table (solver/<module>/params.cpp).
  for (auto section : {fd_param_specs, sph_param_specs, grid_param_specs, thermal_param_specs,
                       sph2d_param_specs})
    for (auto& spec : section()) t.push_back(std::move(spec));
  return t;
}

size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t sub = prev[j - 1] + (std::tolower(a[i - 1]) == std::tolower(b[j - 1]) ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string fmt_number(double v) {
  std::ostringstream os;
  os.precision(6);
  os << v;
  return os.str();
}

}  // namespace

bool ParamSpec::acts_mid_run_in(std::string_view solver) const {
  return std::find(mid_run.begin(), mid_run.end(), solver) != mid_run.end();
}

std::string describe_mid_run(const ParamSpec& spec) {
  if (spec.mid_run.empty()) return "no (on restart)";
  std::string out;
  for (const auto& solver : spec.mid_run) out += (out.empty() ? "" : ", ") + solver;
  return out;
}

bool parse_decimal(std::string_view text, double& value) {
  size_t i = 0;
  const auto digits = [&] {
    const size_t start = i;
    while (i < text.size() && std::isdigit(static_cast<unsigned char>(text[i]))) ++i;
    return i - start;
  };
  if (i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
  size_t mantissa = digits();
  if (i < text.size() && text[i] == '.') ++i, mantissa += digits();
  if (mantissa == 0) return false;
  if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    if (i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
    if (digits() == 0) return false;
  }
  if (i != text.size()) return false;
  const std::string str(text);
  errno = 0;
  value = std::strtod(str.c_str(), nullptr);
  return errno != ERANGE || std::fabs(value) < 1.0;  // underflow to ~0 is a number
}

const std::vector<ParamSpec>& param_table() {
  static const std::vector<ParamSpec> table = build_table();
  return table;
}

const ParamSpec* find_param(std::string_view name) {
  for (const auto& p : param_table())
    if (p.name == name) return &p;
  return nullptr;
}

std::string nearest_param_name(std::string_view name) {
  std::string best;
  size_t best_d = std::string::npos;
  for (const auto& p : param_table()) {
    const size_t d = edit_distance(name, p.name);
    if (d < best_d) best_d = d, best = p.name;
  }
  const size_t limit = std::max<size_t>(2, name.size() / 3);
  return best_d <= limit ? best : std::string();
}

std::string describe_allowed(const ParamSpec& s) {
  std::ostringstream os;
  switch (s.kind) {
    case K::Real:
      os << "a real number in [" << fmt_number(s.min) << ", " << fmt_number(s.max) << "]";
      if (s.unit != "1") os << " " << s.unit;
      break;
    case K::Integer:
      os << "an integer in [" << fmt_number(s.min) << ", " << fmt_number(s.max) << "]";
      break;
    case K::Boolean: os << "true or false (1 or 0)"; break;
    case K::Choice: {
      os << "one of ";
      for (size_t i = 0; i < s.choices.size(); ++i) os << (i ? ", " : "") << s.choices[i];
      break;
    }
  }
  return os.str();
}

std::string format_param_value(const ParamSpec& s, double v) {
  switch (s.kind) {
    case K::Boolean: return v != 0 ? "true" : "false";
    case K::Choice: return s.choices.at(static_cast<size_t>(v));
    case K::Integer: return std::to_string(static_cast<long>(v));
    default: return fmt_number(v);
  }
}

Params::Params() {
  for (const auto& p : param_table()) values_.push_back(p.default_value);
}

size_t Params::index_of(std::string_view name) const {
  const auto& t = param_table();
  for (size_t i = 0; i < t.size(); ++i)
    if (t[i].name == name) return i;
  std::string msg = "unknown parameter '" + std::string(name) + "'";
  const std::string hint = nearest_param_name(name);
  if (!hint.empty()) msg += " (did you mean '" + hint + "'?)";
  msg += "; 'adlayer params' lists all parameters";
  throw ParamError(msg);
}

int Params::choice_value(std::string_view name, const void* type) const {
  const size_t i = index_of(name);
  const auto& spec = param_table()[i];
  if (spec.kind != K::Choice || spec.choice_type != type)
    throw std::logic_error("parameter '" + spec.name + "' is not a choice of this enumeration");
  return spec.choice_values.at(static_cast<size_t>(values_[i]));
}

double Params::real(std::string_view name) const { return values_[index_of(name)]; }
long Params::integer(std::string_view name) const {
  return static_cast<long>(values_[index_of(name)]);
}
bool Params::boolean(std::string_view name) const { return values_[index_of(name)] != 0.0; }
const std::string& Params::choice(std::string_view name) const {
  const size_t i = index_of(name);
  const auto& spec = param_table()[i];
  if (spec.kind != K::Choice) throw ParamError("parameter '" + spec.name + "' is not a choice");
  return spec.choices.at(static_cast<size_t>(values_[i]));
}

void Params::set(std::string_view name, double value) {
  const size_t i = index_of(name);
  const auto& s = param_table()[i];
  const auto reject = [&] {
    throw ParamError("parameter '" + s.name + "' = " + fmt_number(value) + " is out of range: " +
                     "allowed is " + describe_allowed(s));
  };
  if (!std::isfinite(value)) reject();
  switch (s.kind) {
    case K::Real:
      if (value < s.min || value > s.max) reject();
      break;
    case K::Integer:
      if (value != std::floor(value))
        throw ParamError("parameter '" + s.name + "' = " + fmt_number(value) +
                         " is not an integer: allowed is " + describe_allowed(s));
      if (value < s.min || value > s.max) reject();
      break;
    case K::Boolean:
      if (value != 0.0 && value != 1.0) reject();
      break;
    case K::Choice:
      if (value != std::floor(value) || value < 0 || value >= double(s.choices.size())) reject();
      break;
  }
  values_[i] = value;
}

void Params::set(std::string_view name, std::string_view text) {
  const size_t i = index_of(name);
  const auto& s = param_table()[i];
  const std::string str(text);
  if (s.kind == K::Choice) {
    for (size_t c = 0; c < s.choices.size(); ++c)
      if (s.choices[c] == str) return set(name, double(c));
    throw ParamError("parameter '" + s.name + "' = '" + str + "' is not allowed: allowed is " +
                     describe_allowed(s));
  }
  if (s.kind == K::Boolean) {
    if (str == "true" || str == "on" || str == "1") return set(name, 1.0);
    if (str == "false" || str == "off" || str == "0") return set(name, 0.0);
    throw ParamError("parameter '" + s.name + "' = '" + str + "' is not allowed: allowed is " +
                     describe_allowed(s));
  }
  double v = 0.0;
  if (!parse_decimal(str, v))
    throw ParamError("parameter '" + s.name + "' = '" + str + "' is not a number: allowed is " +
                     describe_allowed(s));
  set(name, v);
}

void Params::assign(std::string_view nv) {
  const size_t eq = nv.find('=');
  if (eq == std::string_view::npos || eq == 0)
    throw ParamError("expected NAME=VALUE, got '" + std::string(nv) + "'");
  set(nv.substr(0, eq), nv.substr(eq + 1));
}

std::vector<std::pair<std::string, std::string>> Params::changed() const {
  std::vector<std::pair<std::string, std::string>> out;
  const auto& t = param_table();
  for (size_t i = 0; i < t.size(); ++i)
    if (values_[i] != t[i].default_value)
      out.emplace_back(t[i].name, format_param_value(t[i], values_[i]));
  return out;
}

LayerCase Params::layer_case() const {
  return LayerCase{real("rho0"),   real("sound_speed"), real("alpha0"),
                   real("gamma_ad"), real("ion_c"),     real("ion_c_prime")};
}

std::string params_markdown() {
  std::ostringstream os;
  os << "| name | unit | default | allowed | mid-run | description |\n"
        "|---|---|---|---|---|---|\n";
  for (const auto& p : param_table())
    os << "| `" << p.name << "` | " << p.unit << " | " << format_param_value(p, p.default_value)
       << " | " << describe_allowed(p) << " | " << describe_mid_run(p) << " | " << p.doc
       << " |\n";
  return os.str();
}

}  // namespace adl
