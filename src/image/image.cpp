// Image loading (PNG and JPEG through decoders.h, PPM through ppm.h, told apart by their magic
// bytes, never by extension) and PNG saving (png_encoder.h) through a temporary file renamed
// over the target.
#include "image/image.h"

#include <cstring>
#include <string_view>

#include "base/error.h"
#include "base/input_file.h"
#include "base/output_file.h"
#include "base/output_folder.h"
#include "image/decoders.h"
#include "image/png_encoder.h"
#include "image/ppm.h"

namespace pipediff {

static_assert(sizeof(Rgba8) == 4,
              "Rgba8 must be 4 packed bytes: libpng reads and writes it as RGBA");

void check_decoded_size(const std::string& path, long long width, long long height) {
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  if (width <= 0 || height <= 0) {
    throw InputError(path, 0, "says it is " + size + " pixels, which no image is; it is corrupt");
  }
  if (width > max_image_side || height > max_image_side) {
    throw InputError(path, 0,
                     "is " + size + " pixels; pipediff reads images of at most " +
                         std::to_string(max_image_side) + " pixels a side: scale it down");
  }
}

namespace {

bool starts_with_bytes(const std::string& bytes, std::string_view magic) {
  return bytes.size() >= magic.size() && std::string_view(bytes).substr(0, magic.size()) == magic;
}

enum class Format { ppm, png, jpeg };

// Told apart by the first bytes; throws InputError when the file is none of them.
Format format_of(const std::string& bytes, const std::string& path) {
  if (bytes.empty()) {
    throw InputError(path, 0, "the image file is empty (0 bytes); re-export or replace it");
  }
  // Any netpbm magic goes to our reader, which explains which variants it accepts.
  if (bytes.size() >= 2 && bytes[0] == 'P' && bytes[1] >= '1' && bytes[1] <= '7') {
    return Format::ppm;
  }
  if (starts_with_bytes(bytes, "\x89PNG")) return Format::png;
  if (starts_with_bytes(bytes, "\xFF\xD8")) return Format::jpeg;
  throw InputError(path, 0,
                   "not a PNG, JPEG or PPM image (unrecognised first bytes); convert it to PNG");
}

}  // namespace

Image load_image_from_memory(const std::string& bytes, const std::string& name) {
  switch (format_of(bytes, name)) {
    case Format::png: return decode_png(bytes, name);
    case Format::jpeg: return decode_jpeg(bytes, name);
    case Format::ppm: break;
  }
  return read_ppm_from_memory(bytes, name);
}

Image load_image(const std::string& path) {
  return load_image_from_memory(read_input_file(path, "an image"), path);
}

ImageSize read_image_size(const std::string& path) {
  const std::string bytes = read_input_file(path, "an image");
  const Format format = format_of(bytes, path);
  if (format == Format::png) return png_size(bytes, path);
  if (format == Format::jpeg) return jpeg_size(bytes, path);
  const auto [width, height] = ppm_size_from_memory(bytes, path);
  return {width, height};
}

void save_png(const std::string& path, ImageView image) {
  write_output_file(path, encode_png(image, path));
}

void save_png(const OutputFolder& folder, std::string_view name, ImageView image) {
  folder.write(name, encode_png(image, folder.path() + "/" + std::string(name)));
}

}  // namespace pipediff
