#pragma once
// Pixel queries on rendered frames for the renderer tests.
#include <cmath>
#include <cstdlib>

#include "render/context.hpp"
#include "render/frame_data.hpp"
#include "render/plot.hpp"

namespace adl::render::testing {

inline bool near_color(const uint8_t* p, Color c, int tolerance = 60) {
  return std::abs(p[0] - c.r) + std::abs(p[1] - c.g) + std::abs(p[2] - c.b) <= tolerance;
}
// Text is drawn near-black; the grey axis frame and grid are excluded by position.
inline bool is_ink(const uint8_t* p) { return p[0] < 110 && p[1] < 110 && p[2] < 110; }

template <class Pred>
long count_pixels(const Image& im, const Rect& r, Pred pred) {
  long n = 0;
  for (int y = std::max(0, int(r.y0)); y < std::min(im.height, int(r.y1)); ++y)
    for (int x = std::max(0, int(r.x0)); x < std::min(im.width, int(r.x1)); ++x)
      if (pred(im.pixel(x, y))) ++n;
  return n;
}

// Mean x of the pixels in r that satisfy pred; NaN when there are none.
template <class Pred>
double centroid_x(const Image& im, const Rect& r, Pred pred) {
  double sum = 0;
  long n = 0;
  for (int y = std::max(0, int(r.y0)); y < std::min(im.height, int(r.y1)); ++y)
    for (int x = std::max(0, int(r.x0)); x < std::min(im.width, int(r.x1)); ++x)
      if (pred(im.pixel(x, y))) sum += x + 0.5, ++n;
  return n ? sum / n : NAN;
}

}  // namespace adl::render::testing
