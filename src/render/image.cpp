#include "render/image.h"

#include <stdexcept>
#include <string>

namespace ridersim::render {

Image::Image(int width, int height, Rgba8 fill) : width_(width), height_(height) {
  if (width <= 0 || height <= 0)
    throw std::invalid_argument("Image: size must be positive, got " + std::to_string(width) + "x" +
                                std::to_string(height));
  bytes_.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
  for (std::size_t i = 0; i < bytes_.size(); i += 4) {
    bytes_[i] = fill.r;
    bytes_[i + 1] = fill.g;
    bytes_[i + 2] = fill.b;
    bytes_[i + 3] = fill.a;
  }
}

std::size_t Image::offset(int x, int y) const {
  if (x < 0 || y < 0 || x >= width_ || y >= height_)
    throw std::out_of_range("Image: pixel (" + std::to_string(x) + ", " + std::to_string(y) +
                            ") outside " + std::to_string(width_) + "x" + std::to_string(height_));
  return (static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x)) * 4;
}

Rgba8 Image::at(int x, int y) const {
  const std::size_t i = offset(x, y);
  return {bytes_[i], bytes_[i + 1], bytes_[i + 2], bytes_[i + 3]};
}

void Image::set(int x, int y, Rgba8 value) {
  const std::size_t i = offset(x, y);
  bytes_[i] = value.r;
  bytes_[i + 1] = value.g;
  bytes_[i + 2] = value.b;
  bytes_[i + 3] = value.a;
}

}  // namespace ridersim::render
