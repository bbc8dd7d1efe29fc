#pragma once
// The one parameter table of adlayer: every parameter has a name, a unit, a default, a
// valid range (choices: the names of an enumeration), the solvers in which a change acts
// mid-run, and a line of documentation. The command line (--set), the Lua console, the
// window's sliders, the solvers' update_parameters, the docs (adlayer params --markdown)
// and the validation all read this table. Each solver module declares its own section
// (solver/<module>/params.cpp).
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "solver/core/units.hpp"

namespace adl {

enum class ParamKind { Real, Integer, Boolean, Choice };

struct ParamSpec {
  std::string name;
  std::string unit;     // SI unit, "1" for dimensionless, or the unit named in doc
  ParamKind kind;
  double default_value; // for Choice: index into choices
  double min;           // inclusive
  double max;           // inclusive
  std::string doc;      // one line
  std::string group;    // "layer", "fd", "sph", ...
  std::vector<std::string> choices = {};
  std::vector<int> choice_values = {};   // the enumerator of each choice (choice_spec)
  const void* choice_type = nullptr;     // which enumeration: &kChoiceTag<E>
  std::vector<std::string> mid_run = {};  // solvers in which a change acts at once

  // This entry with the solvers in which a change acts mid-run (elsewhere: on restart).
  ParamSpec mid_run_in(std::vector<std::string> solvers) && {
    mid_run = std::move(solvers);
    return std::move(*this);
  }
  bool acts_mid_run_in(std::string_view solver) const;
};

// A choice parameter's values are the enumerators of E, each with its name: reading it
// (Params::choice_as<E>) gives the enumerator, so a renamed or unknown choice cannot fall
// back to another silently.
template <class E>
struct Choice {
  E value;
  const char* name;
};
template <class E>
inline constexpr char kChoiceTag = 0;

template <class E>
ParamSpec choice_spec(std::string name, E default_value, const std::vector<Choice<E>>& choices,
                      std::string doc, std::string group) {
  ParamSpec s{std::move(name), "1", ParamKind::Choice, -1.0, 0.0, double(choices.size()) - 1.0,
              std::move(doc), std::move(group)};
  for (size_t i = 0; i < choices.size(); ++i) {
    s.choices.emplace_back(choices[i].name);
    s.choice_values.push_back(static_cast<int>(choices[i].value));
    if (choices[i].value == default_value) s.default_value = double(i);
  }
  s.choice_type = &kChoiceTag<E>;
  return s;
}

// Bad input: names the parameter and what is allowed.
class ParamError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

const std::vector<ParamSpec>& param_table();
// Sections of the table, one per module (solver/<module>/params.cpp; the layer's in
// solver/core/params.cpp, the energy equation's in solver/physics/thermal_params.cpp).
std::vector<ParamSpec> fd_param_specs();
std::vector<ParamSpec> sph_param_specs();
std::vector<ParamSpec> grid_param_specs();
std::vector<ParamSpec> thermal_param_specs();
std::vector<ParamSpec> sph2d_param_specs();
const ParamSpec* find_param(std::string_view name);
// Nearest table name by edit distance (for "did you mean" hints); empty if none is close.
std::string nearest_param_name(std::string_view name);
// The allowed values of a parameter, in words ("a real number in [0, 100] 1").
std::string describe_allowed(const ParamSpec& spec);
std::string format_param_value(const ParamSpec& spec, double value);
// The solvers in which a change acts mid-run, in words ("sph", "fd, grid, sph", "no (on
// restart)").
std::string describe_mid_run(const ParamSpec& spec);
// Strict decimal number syntax (sign, digits, point, exponent; no hex, inf, nan, spaces or
// trailing text); false if text is not such a number or overflows.
bool parse_decimal(std::string_view text, double& value);

class Params {
 public:
  Params();  // defaults: the paper's case

  double real(std::string_view name) const;
  long integer(std::string_view name) const;
  bool boolean(std::string_view name) const;
  const std::string& choice(std::string_view name) const;
  // The enumerator of a choice parameter declared with choice_spec<E>; std::logic_error if
  // it was declared with another enumeration.
  template <class E>
  E choice_as(std::string_view name) const {
    return static_cast<E>(choice_value(name, &kChoiceTag<E>));
  }

  // Validated assignment; throws ParamError naming the parameter and the allowed range.
  void set(std::string_view name, double value);
  void set(std::string_view name, std::string_view text);  // parses numbers, bools, choices
  void assign(std::string_view name_equals_value);         // "NAME=VALUE"

  // Values that differ from the table's defaults: (name, formatted value).
  std::vector<std::pair<std::string, std::string>> changed() const;
  double value_at(size_t index) const { return values_[index]; }

  LayerCase layer_case() const;
  TildeUnits tilde_units() const { return TildeUnits::from(layer_case()); }

 private:
  size_t index_of(std::string_view name) const;
  int choice_value(std::string_view name, const void* type) const;
  std::vector<double> values_;
};

// Markdown table of all parameters (docs/parameters.md is generated from it).
std::string params_markdown();

}  // namespace adl
