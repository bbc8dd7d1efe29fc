#include "render/sprites.hpp"

#include <algorithm>
#include <cmath>

namespace adl::render {
namespace {
int sprite_size(float radius, float ring_width) {
  return 2 * int(std::ceil(radius + ring_width / 2 + 1.0f));
}
}  // namespace

void MarkerSprites::reserve(ImFontAtlas& atlas, float ring_width) {
  ring_width_ = ring_width;
  discs_.clear();
  rings_.clear();
  for (float r = kStep; r <= kMaxRadius + 1e-3f; r += kStep) {
    const int n = sprite_size(r, ring_width);
    discs_.push_back({atlas.AddCustomRectRegular(n, n), n, {}, {}});
    rings_.push_back({atlas.AddCustomRectRegular(n, n), n, {}, {}});
  }
}

void MarkerSprites::rasterize(ImFontAtlas& atlas) {
  unsigned char* pixels = nullptr;
  int width = 0, height = 0;
  atlas.GetTexDataAsRGBA32(&pixels, &width, &height);
  for (size_t k = 0; k < discs_.size(); ++k) {
    const float r = kStep * (k + 1);
    for (int pass = 0; pass < 2; ++pass) {
      Sprite& s = pass == 0 ? discs_[k] : rings_[k];
      const ImFontAtlasCustomRect* rect = atlas.GetCustomRectByIndex(s.rect_id);
      atlas.CalcCustomRectUV(rect, &s.uv0, &s.uv1);
      const float c = 0.5f * s.size;
      for (int y = 0; y < s.size; ++y)
        for (int x = 0; x < s.size; ++x) {
          // Coverage from the distance of the pixel centre to the edge (1-pixel ramp).
          const float d = std::hypot(x + 0.5f - c, y + 0.5f - c);
          const float a = pass == 0 ? r - d + 0.5f : ring_width_ / 2 - std::fabs(d - r) + 0.5f;
          unsigned char* p = pixels + 4 * (size_t(rect->Y + y) * width + rect->X + x);
          p[0] = p[1] = p[2] = 255;
          p[3] = (unsigned char)std::lround(255.0f * std::clamp(a, 0.0f, 1.0f));
        }
    }
  }
}

void MarkerSprites::draw(ImDrawList* list, const std::vector<Sprite>& set, ImVec2 center,
                         float radius, ImU32 color, bool filled) const {
  const int k = int(std::lround(radius / kStep)) - 1;
  if (k < 0 || k >= int(set.size())) {
    if (filled)
      list->AddCircleFilled(center, radius, color, 16);
    else
      list->AddCircle(center, radius, color, 16, ring_width_);
    return;
  }
  const Sprite& s = set[k];
  const float h = 0.5f * s.size;
  list->PrimReserve(6, 4);
  list->PrimRectUV(ImVec2(center.x - h, center.y - h), ImVec2(center.x + h, center.y + h), s.uv0,
                   s.uv1, color);
}

void MarkerSprites::disc(ImDrawList* list, ImVec2 center, float radius, ImU32 color) const {
  draw(list, discs_, center, radius, color, true);
}

void MarkerSprites::ring(ImDrawList* list, ImVec2 center, float radius, ImU32 color) const {
  draw(list, rings_, center, radius, color, false);
}

}  // namespace adl::render
