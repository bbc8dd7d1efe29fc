#pragma once
// What the renderer draws: plain arrays, labels and facts. render/ knows no physics;
// the app fills a FrameData from solver output (app/frames.cpp).
//
// Text fields are UTF-8 with a small markup understood by render/text.hpp:
//   "v_d"  or "v_{d,i}"  subscript;   "kg/m^3" or "10^{-3}"  superscript;
//   combining marks (U+0300..U+036F, e.g. "ρ̃" = ρ + U+0303) sit centred over the
//   previous glyph.
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace adl::render {

struct Color {
  uint8_t r = 0, g = 0, b = 0, a = 255;
};

// Colour-blind safe palette (Okabe & Ito 2008), in an order that keeps neighbours apart.
namespace palette {
constexpr Color blue{0, 114, 178, 255};
constexpr Color vermillion{213, 94, 0, 255};
constexpr Color green{0, 158, 115, 255};
constexpr Color purple{204, 121, 167, 255};
constexpr Color orange{230, 159, 0, 255};
constexpr Color sky{86, 180, 233, 255};
constexpr Color black{0, 0, 0, 255};
constexpr Color grey{120, 120, 120, 255};
constexpr Color yellow{240, 228, 66, 255};
// The i-th colour of a series cycle (blue, vermillion, green, purple, orange, sky, black).
Color cycle(size_t i);
// What each colour means, the same in the strip, the panels and the window.
constexpr Color ion = vermillion;           // ions (particles and their profiles)
constexpr Color ion_light = {240, 170, 130, 255};  // ions at an earlier time (light tint)
constexpr Color neutral = blue;             // neutrals
constexpr Color ion_bared = yellow;         // a bared ion (disc with a black rim)
constexpr Color ion_escaped = purple;       // an escaped ion (diamond with a black rim)
constexpr Color followed = black;           // the followed ion (ring and label)
constexpr Color reference = {70, 70, 70, 255};  // reference solutions: dark grey lines
constexpr Color initial = {150, 150, 150, 255}; // the initial state: light grey dashes
// The i-th reference line's colour (dark greys), so that references stay neutral lines.
Color reference_shade(size_t i);
}  // namespace palette

struct Axis {
  std::string title;  // with units, e.g. "B̃ (nT)"
  bool log = false;   // log10 scale; non-positive values are skipped
  // Range; NaN means "from the data" (with a small margin on linear axes).
  double min = std::numeric_limits<double>::quiet_NaN();
  double max = std::numeric_limits<double>::quiet_NaN();
};

struct Interval {
  double from = 0, to = 0;  // in x data units
};

enum class SeriesStyle { Line, Dashed, Points };

// Per-point flags of a Points series (drawn as a ring around the point).
enum PointFlag : uint8_t { kPointHighlight = 1 };

struct Series {
  std::string label;  // legend entry; empty: not in the legend
  SeriesStyle style = SeriesStyle::Line;
  Color color = palette::blue;
  float width = 2.0f;         // line width or point radius, pixels at 720 rows
  std::vector<double> x, y;   // same length
  std::vector<uint8_t> flags; // empty or one per point (PointFlag bits)
};

enum class Corner { TopRight, TopLeft, BottomRight, BottomLeft };

struct Panel {
  std::string title;  // above the plot, may be empty
  Axis x, y;
  Corner legend = Corner::TopRight;
  Corner notes_corner = Corner::TopLeft;  // moved next to the legend if the two would overlap
  std::vector<Interval> shaded;      // grey bands over the full height (e.g. out of cloud)
  std::string shaded_label;          // legend entry of the bands, empty for none
  // A second kind of band, in its own (warm) tint and legend entry, for one other meaning
  // (e.g. the isobarically unstable stretches): one meaning per shading.
  std::vector<Interval> marked;
  std::string marked_label;
  std::vector<Series> series;
  std::vector<std::string> notes;    // drawn inside the plot, top left (e.g. "L1 = 2.3e-3")
};

// Particle flags of the strip.
enum ParticleFlag : uint8_t {
  kParticleBoundary = 1,  // boundary (ghost) particle: hollow marker
  kParticleBared = 2,     // bared ion (no neutral neighbour): highlighted
  kParticleEscaped = 4,   // ion that left the cloud: a diamond
  kParticleFollowed = 8,  // the followed ion: a black ring and its label
};

struct ParticleRow {
  std::string label;              // "ions", "neutrals"
  Color color = palette::blue;
  std::vector<double> z;
  std::vector<uint8_t> flags;     // empty or one per particle (ParticleFlag bits)
  // Empty or one per particle: the marker's place across the band follows the id (stable
  // when the order changes), else the index.
  std::vector<long> ids;
  // Optional short trails, one per particle (empty vectors allowed): earlier positions,
  // oldest first. Drawn fading towards the oldest.
  std::vector<std::vector<double>> trails;
};

struct ParticleStrip {
  std::string title;
  Axis x;                         // z axis (log is ignored)
  std::vector<Interval> shaded;
  std::vector<ParticleRow> rows;  // drawn top to bottom
  // Counters drawn inside the plot's bottom left and right corners (e.g. escapes by side).
  std::string note_left, note_right;
  std::string followed_label;     // next to the kParticleFollowed marker, e.g. "ion 17"
  bool empty() const { return rows.empty(); }
};

// Key and value are markup (text.hpp). A wide line puts its value on the row below the key,
// right-aligned: whether it does depends on the line, not on its value, so rows stay put.
struct HudLine {
  std::string key, value;
  bool wide = false;
};

struct FrameData {
  std::string title;               // top of the frame, e.g. "fd   t̃ = 3"
  std::vector<Panel> panels;       // profile panels, in layout order
  ParticleStrip particles;
  std::string hud_title = "state";
  std::vector<HudLine> hud;        // heads-up facts, in order
  std::vector<std::string> log;    // last console lines, oldest first
};

}  // namespace adl::render
