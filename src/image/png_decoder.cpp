// PNG through libpng: 8-bit RGBA whatever the file holds (palette, grey, 16-bit and interlaced
// images converted), stored values as they are (no gamma conversion, as a comparer needs).
// libpng reports errors by longjmp: the functions that may jump own nothing with a destructor;
// their callers allocate and throw.
#include <png.h>

#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <vector>

#include "base/error.h"
#include "image/decoders.h"

namespace pipediff {
namespace {

struct PngSource {
  const unsigned char* data;
  std::size_t size, at = 0;
};

// One libpng read, its error text, and its clean-up.
struct PngRead {
  png_structp png = nullptr;
  png_infop info = nullptr;
  char message[200] = "";
  PngSource source;

  explicit PngRead(const std::string& bytes)
      : source{reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size()} {
    png = png_create_read_struct(PNG_LIBPNG_VER_STRING, this, on_error, on_warning);
    if (png) info = png_create_info_struct(png);
  }
  ~PngRead() { png_destroy_read_struct(&png, &info, nullptr); }
  PngRead(const PngRead&) = delete;
  PngRead& operator=(const PngRead&) = delete;

  static void on_error(png_structp png, png_const_charp text) {
    auto* read = static_cast<PngRead*>(png_get_error_ptr(png));
    std::snprintf(read->message, sizeof read->message, "%s", text);
    png_longjmp(png, 1);
  }
  static void on_warning(png_structp, png_const_charp) {}  // ancillary oddities: not ours to say
  static void from_memory(png_structp png, png_bytep out, png_size_t count) {
    auto* source = static_cast<PngSource*>(png_get_io_ptr(png));
    if (count > source->size - source->at) png_error(png, "the file ends early");
    std::memcpy(out, source->data + source->at, count);
    source->at += count;
  }
};

// Reads the header; false (with read.message) on an error.
bool read_header(PngRead& read, png_uint_32& width, png_uint_32& height) {
  if (setjmp(png_jmpbuf(read.png))) return false;
  png_set_read_fn(read.png, &read.source, PngRead::from_memory);
  png_read_info(read.png, read.info);
  width = png_get_image_width(read.png, read.info);
  height = png_get_image_height(read.png, read.info);
  return true;
}

// Decodes into `rows` (height pointers to width * 4 bytes each); false on an error.
bool read_rgba(PngRead& read, png_bytep* rows, png_uint_32 width) {
  if (setjmp(png_jmpbuf(read.png))) return false;
  png_set_read_fn(read.png, &read.source, PngRead::from_memory);
  png_read_info(read.png, read.info);
  png_set_expand(read.png);  // palette to RGB, grey below 8 bits to 8, tRNS to alpha
  png_set_strip_16(read.png);
  png_set_gray_to_rgb(read.png);
  png_set_add_alpha(read.png, 0xff, PNG_FILLER_AFTER);
  png_set_interlace_handling(read.png);
  png_read_update_info(read.png, read.info);
  if (png_get_rowbytes(read.png, read.info) != png_size_t(width) * 4) {
    png_error(read.png, "unexpected row layout");
  }
  png_read_image(read.png, rows);
  return true;
}

[[noreturn]] void fail(const std::string& path, const PngRead& read, const char* what) {
  throw InputError(path, 0,
                   std::string(what) + " (" + (*read.message ? read.message : "no reason given") +
                       "); the file is damaged or truncated");
}

}  // namespace

ImageSize png_size(const std::string& bytes, const std::string& path) {
  // libpng refuses a very large image only past its own limits: read the IHDR chunk (width
  // and height, big-endian, at bytes 16 and 20) first so the message says what is wrong.
  if (bytes.size() >= 24 && bytes.compare(12, 4, "IHDR") == 0) {
    const auto be32 = [&](std::size_t at) {
      const auto* b = reinterpret_cast<const unsigned char*>(bytes.data()) + at;
      return (long long)b[0] << 24 | b[1] << 16 | b[2] << 8 | b[3];
    };
    check_decoded_size(path, be32(16), be32(20));
  }
  PngRead read(bytes);
  if (!read.info) throw InputError(path, 0, "cannot start the PNG decoder (out of memory?)");
  png_uint_32 width = 0, height = 0;
  if (!read_header(read, width, height)) fail(path, read, "cannot read the PNG header");
  check_decoded_size(path, width, height);
  return {int(width), int(height)};
}

Image decode_png(const std::string& bytes, const std::string& path) {
  const ImageSize size = png_size(bytes, path);
  Image image(size.width, size.height);
  std::vector<png_bytep> rows(std::size_t(size.height));
  for (int y = 0; y < size.height; ++y) {
    rows[std::size_t(y)] = reinterpret_cast<png_bytep>(&image.pixels[std::size_t(y) * size.width]);
  }
  PngRead read(bytes);
  if (!read.info) throw InputError(path, 0, "cannot start the PNG decoder (out of memory?)");
  if (!read_rgba(read, rows.data(), png_uint_32(size.width))) {
    fail(path, read, "cannot decode the PNG");
  }
  return image;
}

}  // namespace pipediff
