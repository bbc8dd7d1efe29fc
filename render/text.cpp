#include "render/text.hpp"

#include <imgui_internal.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <vector>

namespace adl::render {
namespace {

// Latin, Greek, combining diacritics, punctuation, super/subscripts, arrows, maths.
const ImWchar kGlyphRanges[] = {
    0x0020, 0x017F,  // Basic Latin, Latin-1, Latin Extended-A
    0x0300, 0x036F,  // combining diacritical marks (tilde U+0303, macron, dot, ...)
    0x0370, 0x03FF,  // Greek
    0x1E00, 0x1EFF,  // Latin Extended Additional (precomposed ṽ, ẑ, ...)
    0x2010, 0x2027,  // dashes, quotes, bullet, ellipsis
    0x2030, 0x205E,  // per mille, primes
    0x2070, 0x209F,  // superscripts and subscripts
    0x2190, 0x21FF,  // arrows
    0x2200, 0x22FF,  // mathematical operators (minus, infinity, approx, ...)
    0,
};

bool is_combining(unsigned c) { return c >= 0x0300 && c <= 0x036F; }

// A run of code points at one script level: 0 normal, -1 subscript, +1 superscript.
struct Run {
  std::vector<unsigned> chars;
  int level = 0;
};

std::vector<unsigned> decode_utf8(const std::string& s) {
  std::vector<unsigned> out;
  const char* p = s.c_str();
  const char* end = p + s.size();
  while (p < end) {
    unsigned c = 0;
    const int n = ImTextCharFromUtf8(&c, p, end);
    if (n <= 0) break;
    p += n;
    out.push_back(c);
  }
  return out;
}

std::vector<Run> parse_markup(const std::string& text, bool markup) {
  const std::vector<unsigned> cs = decode_utf8(text);
  std::vector<Run> runs(1);
  if (!markup) {
    runs[0].chars = cs;
    return runs;
  }
  auto push = [&](int level) {
    if (runs.back().level != level) {
      if (!runs.back().chars.empty()) runs.emplace_back();
      runs.back().level = level;
    }
  };
  for (size_t i = 0; i < cs.size(); ++i) {
    const unsigned c = cs[i];
    if (c == '\\' && i + 1 < cs.size() &&
        (cs[i + 1] == '_' || cs[i + 1] == '^' || cs[i + 1] == '\\')) {
      runs.back().chars.push_back(cs[++i]);  // an escaped mark is a plain character
      continue;
    }
    if ((c == '_' || c == '^') && i + 1 < cs.size()) {
      const int level = c == '_' ? -1 : 1;
      push(level);
      if (cs[i + 1] == '{') {
        size_t j = i + 2;
        for (; j < cs.size() && cs[j] != '}'; ++j) runs.back().chars.push_back(cs[j]);
        i = j;  // at '}' (or the end)
      } else {
        runs.back().chars.push_back(cs[++i]);
        // A combining mark right after belongs to the same glyph.
        while (i + 1 < cs.size() && is_combining(cs[i + 1])) runs.back().chars.push_back(cs[++i]);
      }
      push(0);
      continue;
    }
    runs.back().chars.push_back(c);
  }
  return runs;
}

// Lays out the text; with a list, draws it. Returns the box size.
ImVec2 layout(ImDrawList* list, const TextStyle& style, ImVec2 pos, ImU32 color,
              const std::string& text) {
  ImFont* normal = style.font;
  const float size = normal->FontSize;
  const float baseline = pos.y + normal->Ascent;
  float x = pos.x;
  for (const Run& run : parse_markup(text, style.markup)) {
    ImFont* font = run.level == 0 ? normal : style.small;
    const float run_baseline =
        baseline + (run.level < 0 ? 0.22f * size : run.level > 0 ? -0.38f * size : 0.0f);
    const float top = run_baseline - font->Ascent;
    const ImFontGlyph* previous = nullptr;
    float previous_x = 0;
    for (unsigned c : run.chars) {
      const ImFontGlyph* g = font->FindGlyph(ImWchar(c));
      if (!g) continue;
      if (is_combining(c) && previous) {
        // Centre the mark over the previous glyph's ink, just above it.
        const float gap = 0.05f * size;
        const float mx = previous_x + 0.5f * (previous->X0 + previous->X1) - 0.5f * (g->X0 + g->X1);
        const float my = top + previous->Y0 - gap - g->Y1;
        if (list) font->RenderChar(list, font->FontSize, ImVec2(std::floor(mx), std::floor(my)),
                                   color, ImWchar(c));
        continue;
      }
      if (list && c != ' ')
        font->RenderChar(list, font->FontSize, ImVec2(std::floor(x), std::floor(top)), color,
                         ImWchar(c));
      previous = g;
      previous_x = std::floor(x);
      x += g->AdvanceX;
    }
  }
  return ImVec2(x - pos.x, size);
}

}  // namespace

Fonts load_fonts(ImFontAtlas& atlas, const std::string& font_path, float scale) {
  if (!std::filesystem::is_regular_file(font_path))
    throw std::runtime_error("font '" + font_path +
                             "' not found: install Debian's fonts-dejavu-core "
                             "(apt-get install fonts-dejavu-core)");
  auto add = [&](float pixels) {
    ImFontConfig cfg;
    cfg.OversampleH = 2;
    cfg.OversampleV = 1;
    ImFont* f = atlas.AddFontFromFileTTF(font_path.c_str(), std::round(pixels * scale), &cfg,
                                         kGlyphRanges);
    if (!f) throw std::runtime_error("font '" + font_path + "' could not be loaded");
    return f;
  };
  Fonts fonts;
  fonts.scale = scale;
  fonts.hud = add(15.0f);  // first: ImGui's default font
  fonts.label = add(15.0f);
  fonts.title = add(18.0f);
  fonts.small = add(12.0f);
  fonts.sprites.reserve(atlas, std::max(1.0f, std::round(1.25f * scale)));
  if (!atlas.Build()) throw std::runtime_error("ImGui could not build the font atlas");
  fonts.sprites.rasterize(atlas);
  return fonts;
}

std::string escape_markup(const std::string& plain) {
  std::string out;
  for (char c : plain) {
    if (c == '_' || c == '^' || c == '\\') out += '\\';
    out += c;
  }
  return out;
}

ImVec2 measure_text(const TextStyle& style, const std::string& text) {
  return layout(nullptr, style, ImVec2(0, 0), 0, text);
}

void draw_text(ImDrawList* list, const TextStyle& style, ImVec2 pos, ImU32 color,
               const std::string& text) {
  layout(list, style, pos, color, text);
}

void draw_text_aligned(ImDrawList* list, const TextStyle& style, ImVec2 anchor, float align_x,
                       float align_y, ImU32 color, const std::string& text) {
  const ImVec2 box = measure_text(style, text);
  layout(list, style, ImVec2(anchor.x - align_x * box.x, anchor.y - align_y * box.y), color,
         text);
}

void draw_text_vertical(ImDrawList* list, const TextStyle& style, ImVec2 center, ImU32 color,
                        const std::string& text) {
  const ImVec2 box = measure_text(style, text);
  const int first = list->VtxBuffer.Size;
  layout(list, style, ImVec2(std::floor(center.x - box.x / 2), std::floor(center.y - box.y / 2)),
         color, text);
  // Turn the new vertices by 90 degrees counter-clockwise about the centre (y points down).
  for (int i = first; i < list->VtxBuffer.Size; ++i) {
    ImVec2& p = list->VtxBuffer[i].pos;
    const float dx = p.x - center.x, dy = p.y - center.y;
    p = ImVec2(center.x + dy, center.y - dx);
  }
}

}  // namespace adl::render
