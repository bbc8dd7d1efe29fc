#pragma once
// An off-screen OpenGL context (OSMesa, software, no display) with its own RGBA
// colour buffer. A compatibility profile, so that Dear ImGui's OpenGL2 backend draws.
#include <cstddef>
#include <cstdint>
#include <vector>

struct osmesa_context;

namespace adl::render {

// RGBA pixels, rows from the top, 4 bytes per pixel.
struct Image {
  int width = 0, height = 0;
  std::vector<uint8_t> rgba;
  const uint8_t* pixel(int x, int y) const { return &rgba[(size_t(y) * width + x) * 4]; }
};

class GlContext {
 public:
  // Throws std::runtime_error when OSMesa cannot create or bind the context.
  GlContext(int width, int height);
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  void make_current();
  int width() const { return width_; }
  int height() const { return height_; }
  // Finishes drawing and returns the picture, alpha forced to opaque (blending also
  // blends alpha). It is the context's own buffer: valid until the next drawing.
  const Image& finish_frame();

 private:
  osmesa_context* context_ = nullptr;
  int width_, height_;
  Image image_;  // OSMesa renders here, rows from the top (OSMESA_Y_UP = 0)
};

}  // namespace adl::render
