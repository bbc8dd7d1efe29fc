// Axes: data -> pixel maps, data ranges, nice ticks and their labels, tick counts and sizes.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "render/plot.hpp"
#include "render/plot_parts.hpp"

namespace adl::render {

float AxisMap::to_pixel(double v) const {
  const double a = log ? std::log10(lo) : lo, b = log ? std::log10(hi) : hi;
  const double u = ((log ? std::log10(v) : v) - a) / (b - a);
  return float(p0 + u * (p1 - p0));
}

namespace {

const char* kMinus = "\xE2\x88\x92";  // U+2212

std::string with_minus(std::string s) {
  if (!s.empty() && s[0] == '-') s = kMinus + s.substr(1);
  return s;
}

std::string format_fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  std::string s = buf;
  if (s == "-0" || s.find_first_not_of("-0.") == std::string::npos) s = "0";
  return with_minus(s);
}

std::string format_power(int exponent) {
  return "10^{" + with_minus(std::to_string(exponent)) + "}";
}

// v = m 10^k written as "m×10^{k}" (m may be 1: "10^{k}").
std::string format_scientific(double v, int exponent, int decimals) {
  if (v == 0) return "0";
  const double m = v / std::pow(10.0, exponent);
  if (std::fabs(std::fabs(m) - 1.0) < 1e-9) return (m < 0 ? kMinus : "") + format_power(exponent);
  return format_fixed(m, decimals) + "\xC3\x97" + format_power(exponent);  // U+00D7
}

std::vector<Tick> linear_ticks(double lo, double hi, int target) {
  std::vector<Tick> ticks;
  const double span = hi - lo;
  if (!(span > 0) || !std::isfinite(span)) return ticks;
  // The finest 1-2-2.5-5 step that gives at most target ticks.
  target = std::max(target, 2);
  const int k0 = int(std::floor(std::log10(span))) - 3;
  double step = 0, step_m = 0;
  int decimals = 0, step_k = 0;
  for (int k = k0; k <= k0 + 6 && step == 0; ++k) {
    const double base = std::pow(10.0, k);
    for (double m : {1.0, 2.0, 2.5, 5.0}) {
      const double candidate = m * base;
      const long count = long(std::floor(hi / candidate + 1e-9) - std::ceil(lo / candidate - 1e-9)) + 1;
      if (count <= target) {
        step = candidate, step_m = m, step_k = k;
        decimals = std::max(0, -k + (m == 2.5 ? 1 : 0));
        break;
      }
    }
  }
  if (step == 0) return ticks;
  const double largest = std::max(std::fabs(lo), std::fabs(hi));
  const int magnitude = int(std::floor(std::log10(largest)));
  const bool scientific = largest >= 1e5 || largest < 1e-3;
  const long first = long(std::ceil(lo / step - 1e-9));
  const long last = long(std::floor(hi / step + 1e-9));
  for (long i = first; i <= last; ++i) {
    // i m 10^k, divided rather than multiplied by 10^-k so that 0.6 is exactly 6 / 10.
    const double v = step_k >= 0 ? i * step_m * std::pow(10.0, step_k) : i * step_m / std::pow(10.0, -step_k);
    const std::string label =
        scientific ? format_scientific(v, magnitude, std::max(0, magnitude - int(std::floor(std::log10(step)))))
                   : format_fixed(v, decimals);
    ticks.push_back({v, true, label});
    // Minor ticks: halves of the major step.
    if (i < last) ticks.push_back({v + step / 2, false, ""});
  }
  return ticks;
}

std::vector<Tick> log_ticks(double lo, double hi, int target) {
  const int a = int(std::floor(std::log10(lo) + 1e-9)), b = int(std::ceil(std::log10(hi) - 1e-9));
  if (b - a < 2) {  // less than about a decade: linear ticks placed on the log axis
    std::vector<Tick> ticks = linear_ticks(lo, hi, target);
    ticks.erase(std::remove_if(ticks.begin(), ticks.end(), [](const Tick& t) { return t.value <= 0; }),
                ticks.end());
    return ticks;
  }
  const int every = std::max(1, int(std::ceil(double(b - a) / std::max(1, target))));
  std::vector<Tick> ticks;
  for (int e = a; e <= b; ++e) {
    const double decade = std::pow(10.0, e);
    if (decade >= lo * (1 - 1e-9) && decade <= hi * (1 + 1e-9))
      ticks.push_back({decade, e % every == 0, e % every == 0 ? format_power(e) : ""});
    if (every == 1)
      for (int m = 2; m <= 9; ++m) {
        const double v = m * decade;
        if (v >= lo && v <= hi) ticks.push_back({v, false, ""});
      }
  }
  return ticks;
}

}  // namespace

std::vector<Tick> nice_ticks(double lo, double hi, bool log, int target_count) {
  if (lo > hi) std::swap(lo, hi);
  if (log) return (lo > 0) ? log_ticks(lo, hi, target_count) : std::vector<Tick>{};
  return linear_ticks(lo, hi, target_count);
}

void axis_range(const Axis& axis, const std::vector<const std::vector<double>*>& data, double& lo,
                double& hi) {
  double a = INFINITY, b = -INFINITY;
  for (const auto* values : data)
    for (double v : *values)
      if (std::isfinite(v) && (!axis.log || v > 0)) a = std::min(a, v), b = std::max(b, v);
  if (!std::isfinite(a)) a = axis.log ? 0.1 : 0.0, b = axis.log ? 10.0 : 1.0;
  if (a == b) {
    const double d = axis.log ? 0 : (a == 0 ? 1.0 : std::fabs(a) * 0.1);
    a = axis.log ? a / 2 : a - d;
    b = axis.log ? b * 2 : b + d;
  }
  if (axis.log) {
    const double m = std::pow(b / a, 0.04);
    a /= m, b *= m;
  } else {
    const double m = 0.04 * (b - a);
    a -= m, b += m;
  }
  lo = std::isnan(axis.min) ? a : axis.min;
  hi = std::isnan(axis.max) ? b : axis.max;
  if (axis.log && lo <= 0) lo = hi / 1e6;
  if (!(hi > lo)) hi = lo + (axis.log ? lo : 1.0);
}

namespace plot_parts {

// At most one labelled tick per 70 (x) or 50 (y) pixels at 720 rows.
int x_tick_target(const Rect& plot, const Fonts& f) {
  return std::clamp(int(plot.width() / (70.0f * f.scale)), 3, 10);
}
int y_tick_target(const Rect& plot, const Fonts& f) {
  return std::clamp(int(plot.height() / (50.0f * f.scale)), 3, 8);
}
// Decade labels are short: allow them closer.
int log_tick_target(const Rect& plot, const Fonts& f) {
  return std::clamp(int(plot.height() / (32.0f * f.scale)), 3, 12);
}

float tick_length(const Fonts& f) { return 6.0f * f.scale; }
float pad(const Fonts& f) { return 6.0f * f.scale; }

TextStyle label_style(const Fonts& f) { return {f.label, f.small}; }
TextStyle title_style(const Fonts& f) { return {f.title, f.small}; }

}  // namespace plot_parts

}  // namespace adl::render
