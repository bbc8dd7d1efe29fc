#pragma once
// Messages drawn over the top of the frame in the window (not in headless frames, movies or
// PNGs): a stop or error of the run (red), the replay of an earlier frame (blue).
#include <string>
#include <vector>

namespace adl::window {

struct Banner {
  enum class Kind { Stop, Replay } kind;
  std::string text;
};

// Dear ImGui calls: the banners stacked from the top, `width` pixels wide (inside a frame).
void draw_banners(const std::vector<Banner>& banners, float width);

}  // namespace adl::window
