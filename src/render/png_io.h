#pragma once
// PNG files for Image (libpng).
//
// writePng never leaves a half-written file under the requested name: it writes a temporary file in the
// same folder and renames it over the target only once the PNG is complete.

#include <string>

#include "render/image.h"

namespace ridersim::render {

/// Writes `image` as an 8-bit RGBA PNG at `path` (atomically, see above). Throws IoError naming `path`
/// if it cannot be written, std::invalid_argument for an empty image.
void writePng(const Image& image, const std::string& path);

/// Size of a PNG file, read from its header.
struct PngInfo {
  int width = 0;
  int height = 0;
};

/// Reads the header of the PNG at `path`. Throws InputError (key "input") if the file is missing or
/// is not a PNG.
PngInfo readPngInfo(const std::string& path);

/// Reads the whole PNG at `path`, converted to 8-bit RGBA. Throws InputError like readPngInfo().
Image readPng(const std::string& path);

}  // namespace ridersim::render
