#pragma once
// An OSMesa (software OpenGL) context with its own colour buffer: OpenGL without an X server or GPU.
//
// Link only OSMesa: libOSMesa exports every gl* entry point itself. With libGL linked as well, the gl
// calls go to libGL, which has no current context, and every image comes out black.

#include <cstdint>
#include <vector>

namespace ridersim::render {

/// Owns an OSMesa RGBA context (24-bit depth, 8-bit stencil) and the width x height buffer it draws
/// into. Not copyable; the context is destroyed with the object.
class OffscreenContext {
 public:
  /// Throws InputError (key "resolution") if the size is not positive or exceeds what OSMesa supports,
  /// std::runtime_error if OSMesa cannot create a context.
  OffscreenContext(int width, int height);
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  /// Makes this context current on the calling thread; call before any gl* call for this buffer.
  void makeCurrent();

  int width() const { return width_; }
  int height() const { return height_; }

  /// The colour buffer, RGBA, row 0 at the *bottom* (OpenGL convention). Valid after glFinish().
  const std::vector<std::uint8_t>& pixels() const { return pixels_; }

  /// Largest width and height this OSMesa accepts [pixels].
  static int maxSize();

 private:
  int width_, height_;
  std::vector<std::uint8_t> pixels_;
  void* context_ = nullptr;  // OSMesaContext, kept opaque so that osmesa.h stays out of this header
};

}  // namespace ridersim::render
