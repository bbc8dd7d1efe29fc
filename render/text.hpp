#pragma once
// Fonts (DejaVu Sans from Debian's fonts-dejavu-core, with Greek and combining marks)
// and text with a small markup, drawn through Dear ImGui draw lists:
//   "v_d", "v_{ion}"   subscript      "m^3", "10^{-3}"   superscript
//   combining marks (U+0300..U+036F) centred above the previous glyph ("ρ̃", "B̃")
//   "\_", "\^", "\\"   a plain '_', '^', '\' (names such as B_c, ion_c_prime: escape_markup)
#include <string>

#include <imgui.h>

#include "render/sprites.hpp"

namespace adl::render {

constexpr const char* kDefaultFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

struct Fonts {
  ImFont* label = nullptr;  // tick labels, legend, notes
  ImFont* title = nullptr;  // axis and panel titles
  ImFont* small = nullptr;  // sub- and superscripts
  ImFont* hud = nullptr;    // heads-up panels (also ImGui's default font)
  float scale = 1.0f;       // pixel sizes relative to a 720-row frame
  MarkerSprites sprites;    // marker discs and rings in the same atlas
};

// Adds the fonts and the marker sprites to the atlas of the current ImGui context. Throws std::runtime_error
// naming the file and the Debian package when the font is missing.
Fonts load_fonts(ImFontAtlas& atlas, const std::string& font_path, float scale);

struct TextStyle {
  ImFont* font;
  ImFont* small;        // for sub- and superscripts
  bool markup = true;   // false: '_' and '^' are plain characters (file names, log lines)
};

// The text with every '_', '^' and '\' escaped, so that markup draws it as it is.
std::string escape_markup(const std::string& plain);

// Size of the text box (width, line height) as draw_text lays it out.
ImVec2 measure_text(const TextStyle& style, const std::string& text);
// Draws text with its box's top-left corner at pos.
void draw_text(ImDrawList* list, const TextStyle& style, ImVec2 pos, ImU32 color,
               const std::string& text);
// Draws text so that the point (align_x, align_y) of its box (0..1 each) lies at anchor.
void draw_text_aligned(ImDrawList* list, const TextStyle& style, ImVec2 anchor, float align_x,
                       float align_y, ImU32 color, const std::string& text);
// Draws text turned 90 degrees counter-clockwise (reading upwards), centred on center.
void draw_text_vertical(ImDrawList* list, const TextStyle& style, ImVec2 center, ImU32 color,
                        const std::string& text);

}  // namespace adl::render
