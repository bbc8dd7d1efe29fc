#pragma once
// Dear ImGui heads-up panels: the state (key / value lines) and the last log lines.
// Fixed positions and sizes, no saved settings, no focus: the same input gives the
// same pixels.
#include <string>
#include <vector>

#include "render/frame_data.hpp"
#include "render/plot.hpp"

namespace adl::render {

// The panels' backgrounds go to fills (opaque, drawn before the ImGui pass).
void draw_hud_panel(const char* id, const std::string& title, const std::vector<HudLine>& lines,
                    const Rect& rect, const Fonts& fonts, const Theme& theme,
                    std::vector<SolidFill>& fills);
void draw_log_panel(const char* id, const std::vector<std::string>& lines, const Rect& rect,
                    const Fonts& fonts, const Theme& theme, std::vector<SolidFill>& fills);
// ImGui style of the heads-up panels (light, square, sized by the fonts' scale).
void apply_hud_style(ImGuiStyle& style, float scale);

}  // namespace adl::render
