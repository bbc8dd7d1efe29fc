#pragma once
// Anti-aliased discs and rings baked into the font atlas, so that a marker is one
// textured quad (2 triangles) instead of a 30-triangle circle: 1000 particles cost
// little in a software rasteriser.
#include <vector>

#include <imgui.h>

namespace adl::render {

class MarkerSprites {
 public:
  static constexpr float kStep = 0.5f;       // radii baked: kStep, 2 kStep, ... kMaxRadius
  static constexpr float kMaxRadius = 16.0f;  // larger markers fall back to ImGui circles

  // Reserves the atlas space (before ImFontAtlas::Build).
  void reserve(ImFontAtlas& atlas, float ring_width);
  // Draws the sprites into the atlas pixels (after Build, before the texture upload).
  void rasterize(ImFontAtlas& atlas);

  void disc(ImDrawList* list, ImVec2 center, float radius, ImU32 color) const;
  // A ring of the reserved width, centred on radius (as ImDrawList::AddCircle).
  void ring(ImDrawList* list, ImVec2 center, float radius, ImU32 color) const;

 private:
  struct Sprite {
    int rect_id = -1;
    int size = 0;  // pixels, square
    ImVec2 uv0, uv1;
  };
  void draw(ImDrawList* list, const std::vector<Sprite>& set, ImVec2 center, float radius,
            ImU32 color, bool filled) const;
  float ring_width_ = 1.0f;
  std::vector<Sprite> discs_, rings_;
};

}  // namespace adl::render
