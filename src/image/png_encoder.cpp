// PNG encoding through libpng into memory. libpng reports errors by longjmp: encode_rows owns
// nothing with a destructor but the output string, which the jump leaves valid; encode_png
// throws.
#include "image/png_encoder.h"

#include <png.h>

#include <csetjmp>
#include <cstdio>
#include <vector>

#include "base/error.h"

namespace pipediff {
namespace {

// zlib's level 2: nearly level 1's speed, files 5 to 10% smaller (level 6 is 3 to 4 times as
// slow again). Up: one subtraction a byte; picking a filter per row costs 2.5 times as much.
constexpr int compression_level = 2;

// One libpng write, its error text, and its clean-up.
struct PngWrite {
  png_structp png = nullptr;
  png_infop info = nullptr;
  char message[200] = "";
  std::string bytes;

  PngWrite() {
    png = png_create_write_struct(PNG_LIBPNG_VER_STRING, this, on_error, on_warning);
    if (png) info = png_create_info_struct(png);
  }
  ~PngWrite() { png_destroy_write_struct(&png, &info); }
  PngWrite(const PngWrite&) = delete;
  PngWrite& operator=(const PngWrite&) = delete;

  static void on_error(png_structp png, png_const_charp text) {
    auto* write = static_cast<PngWrite*>(png_get_error_ptr(png));
    std::snprintf(write->message, sizeof write->message, "%s", text);
    png_longjmp(png, 1);
  }
  static void on_warning(png_structp, png_const_charp) {}
  static void to_memory(png_structp png, png_bytep data, png_size_t count) {
    static_cast<PngWrite*>(png_get_io_ptr(png))->bytes.append(reinterpret_cast<char*>(data), count);
  }
  static void flush(png_structp) {}
};

// Encodes into write.bytes; false (with write.message) on an error.
bool encode_rows(PngWrite& write, ImageView image, png_bytep* rows) {
  if (setjmp(png_jmpbuf(write.png))) return false;
  png_set_write_fn(write.png, &write, PngWrite::to_memory, PngWrite::flush);
  png_set_compression_level(write.png, compression_level);
  png_set_filter(write.png, PNG_FILTER_TYPE_BASE, PNG_FILTER_UP);
  png_set_IHDR(write.png, write.info, png_uint_32(image.width), png_uint_32(image.height), 8,
               PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_BASE,
               PNG_FILTER_TYPE_BASE);
  png_write_info(write.png, write.info);
  png_write_image(write.png, rows);
  png_write_end(write.png, write.info);
  return true;
}

}  // namespace

std::string encode_png(ImageView image, const std::string& name) {
  if (image.width <= 0 || image.height <= 0 || !image.pixels ||
      image.size != std::size_t(image.width) * image.height) {
    throw InputError(name, 0,
                     "cannot save a " + std::to_string(image.width) + "x" +
                         std::to_string(image.height) + " image with " +
                         std::to_string(image.size) + " pixels as PNG");
  }
  std::vector<png_bytep> rows(std::size_t(image.height));
  for (int y = 0; y < image.height; ++y) {
    // libpng takes rows as non-const but only reads them when writing.
    rows[std::size_t(y)] = reinterpret_cast<png_bytep>(
        const_cast<Rgba8*>(image.pixels + std::size_t(y) * image.width));
  }
  PngWrite write;
  if (!write.info) throw InputError(name, 0, "cannot start the PNG encoder (out of memory?)");
  // Photographs compress to about a quarter: room for that, grown by doubling past it.
  write.bytes.reserve(image.size);
  if (!encode_rows(write, image, rows.data())) {
    throw InputError(name, 0,
                     std::string("cannot encode the image as PNG (") + write.message + ")");
  }
  return std::move(write.bytes);
}

}  // namespace pipediff
