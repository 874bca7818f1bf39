#pragma once
// An 8-bit RGBA image held in memory, row 0 at the top (the PNG and screen convention).

#include <cstdint>
#include <vector>

namespace ridersim::render {

/// One pixel: red, green, blue and alpha, 0..255 each.
struct Rgba8 {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
  friend bool operator==(const Rgba8& x, const Rgba8& y) {
    return x.r == y.r && x.g == y.g && x.b == y.b && x.a == y.a;
  }
  friend bool operator!=(const Rgba8& x, const Rgba8& y) { return !(x == y); }
};

/// A width x height RGBA image. Pixel (x, y) has x to the right and y down from the top-left corner.
class Image {
 public:
  Image() = default;
  /// An image filled with `fill`; width and height must be positive (checked by the callers that take
  /// sizes from users, see Renderer).
  Image(int width, int height, Rgba8 fill = {});

  int width() const { return width_; }
  int height() const { return height_; }
  bool empty() const { return width_ == 0 || height_ == 0; }

  Rgba8 at(int x, int y) const;
  void set(int x, int y, Rgba8 value);

  /// The pixels row by row from the top, 4 bytes each (R, G, B, A).
  const std::vector<std::uint8_t>& bytes() const { return bytes_; }
  std::vector<std::uint8_t>& bytes() { return bytes_; }

  friend bool operator==(const Image& a, const Image& b) {
    return a.width_ == b.width_ && a.height_ == b.height_ && a.bytes_ == b.bytes_;
  }

 private:
  std::size_t offset(int x, int y) const;

  int width_ = 0, height_ = 0;
  std::vector<std::uint8_t> bytes_;
};

}  // namespace ridersim::render
