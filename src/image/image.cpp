// Image loading (PNG and JPEG through stb_image, PPM through ppm.h, told apart by their magic
// bytes, never by extension) and PNG saving through a temporary file renamed over the target.
#include "image/image.h"

#include <cstring>
#include <string_view>

#include <stb_image.h>
#include <stb_image_write.h>

#include "base/error.h"
#include "base/output_file.h"
#include "image/ppm.h"

namespace pipediff {

static_assert(sizeof(Rgba8) == 4, "Rgba8 must be 4 packed bytes: stb reads and writes it as RGBA");

namespace {

bool starts_with_bytes(const std::string& bytes, std::string_view magic) {
  return bytes.size() >= magic.size() && std::string_view(bytes).substr(0, magic.size()) == magic;
}

std::string stb_reason() {
  const char* reason = stbi_failure_reason();
  return reason && *reason ? reason : "no reason given";
}

void check_size(const std::string& path, long long width, long long height) {
  if (width <= 0 || height <= 0 || width > max_image_side || height > max_image_side) {
    throw InputError(path, 0,
                     "the image size " + std::to_string(width) + "x" + std::to_string(height) +
                         " is absurd (at most " + std::to_string(max_image_side) +
                         " pixels on a side); the file is probably corrupt");
  }
}

// A PNG's or JPEG's size from its header, refused when absurd, before anything is allocated.
ImageSize stb_size(const std::string& bytes, const std::string& path) {
  const auto* data = reinterpret_cast<const stbi_uc*>(bytes.data());
  // stb refuses very large PNGs only as an "unknown image type": read the IHDR chunk (width
  // and height, big-endian, at bytes 16 and 20) ourselves so the message says what is wrong.
  if (bytes.size() >= 24 && bytes.compare(12, 4, "IHDR") == 0) {
    const auto be32 = [&](std::size_t at) {
      return (long long)data[at] << 24 | data[at + 1] << 16 | data[at + 2] << 8 | data[at + 3];
    };
    check_size(path, be32(16), be32(20));
  }
  int width = 0, height = 0, channels = 0;
  if (!stbi_info_from_memory(data, int(bytes.size()), &width, &height, &channels)) {
    throw InputError(
        path, 0,
        "cannot read the image header (" + stb_reason() + "); the file is damaged or truncated");
  }
  check_size(path, width, height);
  return {width, height};
}

Image decode_with_stb(const std::string& bytes, const std::string& path) {
  const auto* data = reinterpret_cast<const stbi_uc*>(bytes.data());
  const int size = int(bytes.size());
  auto [width, height] = stb_size(bytes, path);
  int channels = 0;
  stbi_uc* pixels = stbi_load_from_memory(data, size, &width, &height, &channels, 4);
  if (!pixels) {
    throw InputError(
        path, 0,
        "cannot decode the image (" + stb_reason() + "); the file is damaged or truncated");
  }
  Image image(width, height);
  std::memcpy(image.pixels.data(), pixels, image.pixels.size() * sizeof(Rgba8));
  stbi_image_free(pixels);
  return image;
}

}  // namespace

namespace {

enum class Format { ppm, stb };

// Told apart by the first bytes; throws InputError when the file is none of them.
Format format_of(const std::string& bytes, const std::string& path) {
  if (bytes.empty()) {
    throw InputError(path, 0, "the image file is empty (0 bytes); re-export or replace it");
  }
  // Any netpbm magic goes to our reader, which explains which variants it accepts.
  if (bytes.size() >= 2 && bytes[0] == 'P' && bytes[1] >= '1' && bytes[1] <= '7') {
    return Format::ppm;
  }
  if (starts_with_bytes(bytes, "\x89PNG") || starts_with_bytes(bytes, "\xFF\xD8")) {
    return Format::stb;
  }
  throw InputError(path, 0,
                   "not a PNG, JPEG or PPM image (unrecognised first bytes); convert it to PNG");
}

}  // namespace

Image load_image_from_memory(const std::string& bytes, const std::string& name) {
  return format_of(bytes, name) == Format::ppm ? read_ppm_from_memory(bytes, name)
                                               : decode_with_stb(bytes, name);
}

Image load_image(const std::string& path) {
  return load_image_from_memory(read_file_bytes(path, "an image"), path);
}

ImageSize read_image_size(const std::string& path) {
  const std::string bytes = read_file_bytes(path, "an image");
  if (format_of(bytes, path) == Format::stb) return stb_size(bytes, path);
  const auto [width, height] = ppm_size_from_memory(bytes, path);
  return {width, height};
}

void save_png(const std::string& path, const Image& image) {
  if (image.width <= 0 || image.height <= 0 ||
      image.pixels.size() != std::size_t(image.width) * image.height) {
    throw InputError(path, 0,
                     "cannot save a " + std::to_string(image.width) + "x" +
                         std::to_string(image.height) + " image with " +
                         std::to_string(image.pixels.size()) + " pixels as PNG");
  }
  std::vector<unsigned char> png;
  auto append = [](void* context, void* data, int size) {
    auto* out = static_cast<std::vector<unsigned char>*>(context);
    const auto* begin = static_cast<const unsigned char*>(data);
    out->insert(out->end(), begin, begin + size);
  };
  if (!stbi_write_png_to_func(append, &png, image.width, image.height, 4, image.pixels.data(),
                              image.width * 4)) {
    throw InputError(path, 0, "cannot encode the image as PNG (out of memory?)");
  }
  write_file_atomically(path,
                        std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
}

}  // namespace pipediff
