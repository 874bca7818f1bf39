#include "render/offscreen_context.h"

#include <GL/osmesa.h>

#include <stdexcept>
#include <string>

#include "core/diagnostics.h"

namespace ridersim::render {

namespace {
// OSMesa's own limit, queried once through a throw-away context (OSMesaGetIntegerv needs one current).
// Mesa 22 reports 16384; this is the fallback if the query is not answered.
constexpr int kFallbackMaxSize = 4096;
}  // namespace

int OffscreenContext::maxSize() {
  static const int size = [] {
    OSMesaContext probe = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, nullptr);
    if (!probe) return kFallbackMaxSize;
    std::uint8_t pixel[4];
    GLint w = 0, h = 0;
    if (OSMesaMakeCurrent(probe, pixel, GL_UNSIGNED_BYTE, 1, 1)) {
      OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &w);
      OSMesaGetIntegerv(OSMESA_MAX_HEIGHT, &h);
      OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
    }
    OSMesaDestroyContext(probe);
    const int limit = std::min(w, h);
    return limit > 0 ? limit : kFallbackMaxSize;
  }();
  return size;
}

OffscreenContext::OffscreenContext(int width, int height) : width_(width), height_(height) {
  const int limit = maxSize();
  if (width <= 0 || height <= 0 || width > limit || height > limit)
    throw InputError("resolution", "an offscreen image must be between 1x1 and " + std::to_string(limit) + "x" +
                                       std::to_string(limit) + " pixels, got " + std::to_string(width) + "x" +
                                       std::to_string(height));
  pixels_.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
  context_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!context_) throw std::runtime_error("OSMesa could not create an offscreen OpenGL context");
  makeCurrent();
}

OffscreenContext::~OffscreenContext() {
  // Unbind first if current, so that the thread is not left with a destroyed context current.
  if (OSMesaGetCurrentContext() == context_) OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
  OSMesaDestroyContext(static_cast<OSMesaContext>(context_));
}

void OffscreenContext::makeCurrent() {
  if (!OSMesaMakeCurrent(static_cast<OSMesaContext>(context_), pixels_.data(), GL_UNSIGNED_BYTE, width_,
                         height_))
    throw std::runtime_error("OSMesa could not make the offscreen context current (" + std::to_string(width_) +
                             "x" + std::to_string(height_) + ")");
}

}  // namespace ridersim::render
