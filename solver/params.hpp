#pragma once
// The one parameter table of adlayer: every parameter has a name, a unit, a
// default, a valid range and a line of documentation. The command line
// (--set), the Lua console, the docs (adlayer params --markdown) and the
// validation all read this table.
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "solver/units.hpp"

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
};

// Bad input: names the parameter and what is allowed.
class ParamError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

const std::vector<ParamSpec>& param_table();
// Sections of the table, one per solver module (solver/params_<module>.cpp).
std::vector<ParamSpec> fd_param_specs();
std::vector<ParamSpec> sph_param_specs();
std::vector<ParamSpec> grid_param_specs();
std::vector<ParamSpec> thermal_param_specs();
const ParamSpec* find_param(std::string_view name);
// Nearest table name by edit distance (for "did you mean" hints); empty if none is close.
std::string nearest_param_name(std::string_view name);
// The allowed values of a parameter, in words ("a real number in [0, 100] 1").
std::string describe_allowed(const ParamSpec& spec);
std::string format_param_value(const ParamSpec& spec, double value);

class Params {
 public:
  Params();  // defaults: the paper's case

  double real(std::string_view name) const;
  long integer(std::string_view name) const;
  bool boolean(std::string_view name) const;
  const std::string& choice(std::string_view name) const;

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
  std::vector<double> values_;
};

// Markdown table of all parameters (docs/parameters.md is generated from it).
std::string params_markdown();

}  // namespace adl
