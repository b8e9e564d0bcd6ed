// Reading textures and writing PNGs.
#include "images.h"

#include <cctype>

#include <stb_image.h>
#include <stb_image_write.h>
#include <turbojpeg.h>

#include "failure.h"
#include "text.h"

namespace gl33 {
namespace {

// Netpbm's P3 (numbers as text) and P6 (bytes, or two bytes each past a maxval of 255), each
// sample scaled to 8 bits as round(v * 255 / maxval).
class PpmReader {
 public:
  PpmReader(const std::string& path, const std::string& bytes) : path_(path), bytes_(bytes) {}

  Picture read() {
    const bool text = bytes_[1] == '3';
    Picture p;
    p.width = int(header_number());
    p.height = int(header_number());
    maxval_ = header_number();
    if (p.width < 1 || p.height < 1 || p.width > 16384 || p.height > 16384 || maxval_ < 1 ||
        maxval_ > 65535) {
      fail("a size or maxval out of range");
    }
    if (!text) ++at_;  // exactly one whitespace byte before P6's samples
    const std::size_t samples = std::size_t(p.width) * p.height * 3;
    p.rgba.reserve(samples / 3 * 4);
    for (std::size_t i = 0; i < samples; ++i) {
      const unsigned long v = text ? header_number() : binary_sample();
      if (v > maxval_) fail("a sample past maxval");
      p.rgba.push_back(std::uint8_t((2 * v * 255 + maxval_) / (2 * maxval_)));
      if (i % 3 == 2) p.rgba.push_back(255);
    }
    return p;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw Failure(path_ + ": not a PPM this reader takes (" + what + ")");
  }

  // A decimal number after whitespace and `#` comments.
  unsigned long header_number() {
    for (;;) {
      while (at_ < bytes_.size() && std::isspace((unsigned char)bytes_[at_])) ++at_;
      if (at_ < bytes_.size() && bytes_[at_] == '#') {
        while (at_ < bytes_.size() && bytes_[at_] != '\n') ++at_;
        continue;
      }
      break;
    }
    unsigned long v = 0;
    const std::size_t start = at_;
    while (at_ < bytes_.size() && std::isdigit((unsigned char)bytes_[at_]) && v < 1000000)
      v = v * 10 + (bytes_[at_++] - '0');
    if (at_ == start) fail("a number is missing");
    return v;
  }

  unsigned long binary_sample() {
    const std::size_t size = maxval_ > 255 ? 2 : 1;
    if (at_ + size > bytes_.size()) fail("it ends early");
    unsigned long v = (unsigned char)bytes_[at_];
    if (size == 2) v = (v << 8) | (unsigned char)bytes_[at_ + 1];
    at_ += size;
    return v;
  }

  const std::string& path_;
  const std::string& bytes_;
  std::size_t at_ = 2;
  unsigned long maxval_ = 255;
};

// libjpeg-turbo's decoder with its defaults (the accurate integer DCT, fancy upsampling).
Picture read_jpeg(const std::string& path, const std::string& bytes) {
  const tjhandle handle = tjInitDecompress();
  if (!handle) throw Failure(path + ": libjpeg-turbo cannot start");
  const auto data = reinterpret_cast<const unsigned char*>(bytes.data());
  int width = 0, height = 0, subsampling = 0, colourspace = 0;
  Picture p;
  if (tjDecompressHeader3(handle, data, bytes.size(), &width, &height, &subsampling,
                          &colourspace) == 0 &&
      width > 0 && height > 0 && width <= 16384 && height <= 16384) {
    p = {width, height, std::vector<std::uint8_t>(std::size_t(width) * height * 4)};
    if (tjDecompress2(handle, data, bytes.size(), p.rgba.data(), width, 0, height, TJPF_RGBA, 0) !=
        0) {
      p.width = 0;
    }
  }
  const std::string reason = tjGetErrorStr2(handle);
  tjDestroy(handle);
  if (p.width == 0) throw Failure(path + ": cannot be decoded as a JPEG (" + reason + ")");
  return p;
}

}  // namespace

Picture read_picture(const std::string& path) {
  const std::string bytes = read_file(path);
  if (bytes.size() > 2 && bytes[0] == 'P' && (bytes[1] == '3' || bytes[1] == '6'))
    return PpmReader(path, bytes).read();
  if (bytes.size() > 2 && (unsigned char)bytes[0] == 0xFF && (unsigned char)bytes[1] == 0xD8)
    return read_jpeg(path, bytes);
  int width = 0, height = 0, channels = 0;
  stbi_uc* pixels = stbi_load_from_memory(reinterpret_cast<const stbi_uc*>(bytes.data()),
                                          int(bytes.size()), &width, &height, &channels, 4);
  if (!pixels) throw Failure(path + ": cannot be decoded (" + stbi_failure_reason() + ")");
  Picture p{width, height,
            std::vector<std::uint8_t>(pixels, pixels + std::size_t(width) * height * 4)};
  stbi_image_free(pixels);
  return p;
}

void write_png(const std::string& path, const Picture& picture) {
  if (!stbi_write_png(path.c_str(), picture.width, picture.height, 4, picture.rgba.data(),
                      picture.width * 4)) {
    throw Failure(path + ": cannot be written");
  }
}

}  // namespace gl33
