#include "render/png_io.h"

#include <png.h>
#include <unistd.h>

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <memory>

#include "core/diagnostics.h"

namespace ridersim::render {

namespace {

struct FileCloser {
  void operator()(std::FILE* f) const {
    if (f) std::fclose(f);
  }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

// libpng reports errors through a callback that must not return; it jumps back to the setjmp in the
// calling function. The message is kept here so that the caller can throw a C++ exception from
// ordinary code (throwing through libpng's C frames is not safe).
struct PngErrorState {
  char message[256] = "unknown libpng error";
};

void onPngError(png_structp png, png_const_charp message) {
  auto* state = static_cast<PngErrorState*>(png_get_error_ptr(png));
  std::snprintf(state->message, sizeof state->message, "%s", message);
  png_longjmp(png, 1);
}

void onPngWarning(png_structp, png_const_charp) {}

// Writes the rows with libpng; returns false (message in `error`) on a libpng failure. Holds no C++
// objects with destructors, because a libpng error longjmps out of it.
bool encode(std::FILE* file, const Image& image, PngErrorState& error) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &error, onPngError, onPngWarning);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, info ? &info : nullptr);
    return false;
  }
  png_init_io(png, file);
  // Rendered images are mostly flat colour: fast compression loses little size and saves time.
  png_set_compression_level(png, 3);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width()), static_cast<png_uint_32>(image.height()),
               8, PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  const std::size_t stride = static_cast<std::size_t>(image.width()) * 4;
  for (int y = 0; y < image.height(); ++y)
    png_write_row(png, image.bytes().data() + static_cast<std::size_t>(y) * stride);
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  return true;
}

[[noreturn]] void throwWriteError(const std::string& path, const std::string& reason) {
  throw IoError(path, reason);
}

[[noreturn]] void throwReadError(const std::string& path, const std::string& reason) {
  throw InputError("input", "cannot read PNG '" + path + "': " + reason);
}

File openPngForReading(const std::string& path) {
  File file(std::fopen(path.c_str(), "rb"));
  if (!file) throwReadError(path, std::strerror(errno));
  png_byte signature[8] = {};
  if (std::fread(signature, 1, sizeof signature, file.get()) != sizeof signature ||
      png_sig_cmp(signature, 0, sizeof signature) != 0)
    throwReadError(path, "not a PNG file");
  return file;
}

// Decodes a PNG whose 8 signature bytes have been read. With `pixels` null only the header is read.
// No C++ objects with destructors live here (libpng errors longjmp out).
bool decode(std::FILE* file, int& width, int& height, std::uint8_t* (*allocate)(void*, int, int),
            void* target, PngErrorState& error) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &error, onPngError, onPngWarning);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, info ? &info : nullptr, nullptr);
    return false;
  }
  png_init_io(png, file);
  png_set_sig_bytes(png, 8);
  png_read_info(png, info);
  width = static_cast<int>(png_get_image_width(png, info));
  height = static_cast<int>(png_get_image_height(png, info));
  if (allocate) {
    // Normalise every colour type and depth to 8-bit RGBA.
    png_set_expand(png);
    png_set_strip_16(png);
    png_set_gray_to_rgb(png);
    png_set_add_alpha(png, 0xff, PNG_FILLER_AFTER);
    png_read_update_info(png, info);
    std::uint8_t* pixels = allocate(target, width, height);
    const std::size_t stride = static_cast<std::size_t>(width) * 4;
    for (int y = 0; y < height; ++y) png_read_row(png, pixels + static_cast<std::size_t>(y) * stride, nullptr);
    png_read_end(png, nullptr);
  }
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

std::uint8_t* allocateImage(void* target, int width, int height) {
  auto* image = static_cast<Image*>(target);
  *image = Image(width, height);
  return image->bytes().data();
}

}  // namespace

void writePng(const Image& image, const std::string& path) {
  if (image.empty()) throw std::invalid_argument("writePng: the image for '" + path + "' is empty");
  // Same folder as the target, so that the final rename cannot cross file systems.
  const std::string temporary = path + ".partial-" + std::to_string(::getpid());
  File file(std::fopen(temporary.c_str(), "wb"));
  if (!file) throwWriteError(path, std::strerror(errno));
  PngErrorState error;
  const bool encoded = encode(file.get(), image, error);
  const bool flushed = std::fflush(file.get()) == 0;
  const int flushErrno = errno;
  const bool closed = std::fclose(file.release()) == 0;
  if (!encoded || !flushed || !closed) {
    std::remove(temporary.c_str());
    throwWriteError(path, !encoded ? error.message : std::strerror(flushErrno));
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    const int renameErrno = errno;
    std::remove(temporary.c_str());
    throwWriteError(path, std::strerror(renameErrno));
  }
}

PngInfo readPngInfo(const std::string& path) {
  File file = openPngForReading(path);
  PngInfo info;
  PngErrorState error;
  if (!decode(file.get(), info.width, info.height, nullptr, nullptr, error))
    throwReadError(path, error.message);
  return info;
}

Image readPng(const std::string& path) {
  File file = openPngForReading(path);
  Image image;
  int width = 0, height = 0;
  PngErrorState error;
  if (!decode(file.get(), width, height, allocateImage, &image, error)) throwReadError(path, error.message);
  return image;
}

}  // namespace ridersim::render
