#include "render/context.hpp"

#include <GL/gl.h>
#include <GL/osmesa.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

namespace adl::render {

GlContext::GlContext(int width, int height) : width_(width), height_(height) {
  if (width < 16 || height < 16 || width > 8192 || height > 8192)
    throw std::runtime_error("frame size " + std::to_string(width) + "x" +
                             std::to_string(height) + " is outside 16..8192 pixels");
  // OSMesaCreateContextExt gives a compatibility profile (OpenGL 4.5 on llvmpipe).
  context_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!context_) throw std::runtime_error("OSMesa: cannot create an off-screen GL context");
  image_.width = width;
  image_.height = height;
  image_.rgba.assign(size_t(width) * height * 4, 0);
  make_current();
}

GlContext::~GlContext() {
  if (context_) OSMesaDestroyContext(context_);
}

void GlContext::make_current() {
  if (!OSMesaMakeCurrent(context_, image_.rgba.data(), GL_UNSIGNED_BYTE, width_, height_))
    throw std::runtime_error("OSMesa: cannot bind the off-screen GL context");
  OSMesaPixelStore(OSMESA_Y_UP, 0);  // row 0 of the buffer is the top of the picture
}

const Image& GlContext::finish_frame() {
  glFinish();
  // Blending blends alpha too: make every pixel opaque, in place, in word-sized chunks
  // the compiler vectorises (cheaper in llvmpipe than an alpha-masked glClear).
  const uint8_t opaque_bytes[4] = {0, 0, 0, 255};
  uint32_t opaque;
  std::memcpy(&opaque, opaque_bytes, 4);
  constexpr size_t kChunk = 2048;  // pixels
  uint32_t chunk[kChunk];
  uint8_t* data = image_.rgba.data();
  const size_t pixels = image_.rgba.size() / 4;
  for (size_t first = 0; first < pixels; first += kChunk) {
    const size_t n = std::min(kChunk, pixels - first);
    std::memcpy(chunk, data + 4 * first, 4 * n);
    for (size_t k = 0; k < n; ++k) chunk[k] |= opaque;
    std::memcpy(data + 4 * first, chunk, 4 * n);
  }
  return image_;
}

}  // namespace adl::render
