#include "app/pictures/hud_units.hpp"

#include <cmath>
#include <cstdlib>
#include <string>

#include "app/pictures/profile_frames.hpp"
#include "solver/io/quantities.hpp"

namespace adl::app {
namespace {

// The leading number of a heads-up value and the text after it; false when there is none.
bool leading_number(const std::string& value, double& number, std::string& rest) {
  const char* begin = value.c_str();
  char* end = nullptr;
  number = std::strtod(begin, &end);
  if (end == begin) return false;
  rest = end;
  return true;
}

struct Shown {
  double factor;     // display value = tilde value * factor
  std::string unit;  // markup
};
// The axes' units for a quantity's SI unit; none (factor NaN) for the others.
Shown display_unit(const io::Quantity& q) {
  const double f = q.to_si;
  if (!std::isfinite(f)) return {NAN, ""};
  if (q.si_unit == "T") return {f * 1e9, "nT"};
  if (q.si_unit == "m") return {f / si::AU, "AU"};
  if (q.si_unit == "m/s") return {f / 1e3, "km/s"};
  if (q.si_unit == "s") return {f / si::yr, "yr"};
  if (q.si_unit == "T m") return {f * 1e9 / si::AU, "nT AU"};
  if (q.si_unit == "kg/m^3" || q.si_unit == "kg/m^2") return {f, q.si_unit};
  return {NAN, ""};
}

// The file table's name of a heads-up key (the solvers' diagnostics; the key's markup
// escapes, "B\_c", removed).
std::string table_name(const std::string& escaped) {
  std::string key;
  for (char c : escaped)
    if (c != '\\') key += c;
  if (key == "com_z") return "com_z_tilde";
  if (key.rfind("dt_", 0) == 0) return "dt_tilde";  // the step limits (dt_sound, ...)
  return key;
}

// Each number of a text (words between them kept) times the factor, with the unit after it.
std::string numbers_converted(const std::string& text, const Shown& s) {
  std::string out, word;
  const auto flush = [&] {
    char* end = nullptr;
    const double v = std::strtod(word.c_str(), &end);
    out += !word.empty() && *end == '\0' ? short_number(v * s.factor, 5) + " " + s.unit : word;
    word.clear();
  };
  for (char c : text) {
    if (c == ' ') flush(), out += c;
    else word += c;
  }
  flush();
  return out;
}

}  // namespace

void hud_in_physical_units(std::vector<render::HudLine>& lines, const TildeUnits& clock) {
  const double yr = clock.time / si::yr;
  for (auto& line : lines) {
    double v = 0;
    std::string rest;
    if (!leading_number(line.value, v, rest)) continue;
    if (line.key == "t̃") {
      line.key = "t";
      line.value = short_number(v * yr) + " yr   (t̃ = " + short_number(v) + ")";
    } else if (line.key == "Δt̃") {
      line.key = "Δt";
      line.value = short_number(v * yr, 3) + " yr" + rest;
    } else if (table_name(line.key) == "flux budget") {  // "3.52 carried + 0.858 escaped"
      line.value = numbers_converted(line.value, display_unit(io::summary_quantity("flux", clock, NAN)));
    } else if (rest.find_first_not_of(" ") == std::string::npos) {
      const Shown s = display_unit(io::summary_quantity(table_name(line.key), clock, NAN));
      if (std::isfinite(s.factor) && s.unit != "1")
        line.value = short_number(v * s.factor, 6) + " " + s.unit;
    }
  }
}

}  // namespace adl::app
