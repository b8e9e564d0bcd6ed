// PPM reader (netpbm P3 and P6). Rows are stored top first in both the file and Image, so no
// flip is needed.
#include "image/ppm.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "base/error.h"
#include "base/input_file.h"

namespace pipediff {

namespace {

// Walks the header (and a P3 body) token by token, counting lines for messages.
class PpmScanner {
 public:
  PpmScanner(std::string_view bytes, const std::string& name) : bytes_(bytes), name_(name) {}

  std::size_t pos() const { return pos_; }
  int line() const { return line_; }
  bool at_end() const { return pos_ >= bytes_.size(); }
  char peek() const { return bytes_[pos_]; }
  void advance() { ++pos_; }

  [[noreturn]] void fail(const std::string& message) const {
    throw InputError(name_, line_, message);
  }

  // Whitespace and `#` comments, which netpbm allows between any two header tokens.
  void skip_space_and_comments() {
    while (pos_ < bytes_.size()) {
      const char c = bytes_[pos_];
      if (c == '#') {
        while (pos_ < bytes_.size() && bytes_[pos_] != '\n') ++pos_;
      } else if (c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f') {
        if (c == '\n') ++line_;
        ++pos_;
      } else {
        break;
      }
    }
  }

  // A non-negative decimal number; values beyond 2^32 saturate (every caller rejects them).
  std::uint64_t read_number(const char* what) {
    skip_space_and_comments();
    if (at_end())
      fail(std::string("the file ends where the ") + what + " should be; it is truncated");
    if (peek() == '-')
      fail(std::string("the ") + what + " is negative; it must be a positive number");
    if (peek() < '0' || peek() > '9') {
      fail(std::string("expected the ") + what + " (a whole number), found '" + peek() +
           "'; the file is not a valid PPM");
    }
    std::uint64_t value = 0;
    while (!at_end() && peek() >= '0' && peek() <= '9') {
      if (value < (std::uint64_t(1) << 32)) value = value * 10 + std::uint64_t(peek() - '0');
      ++pos_;
    }
    return value;
  }

 private:
  std::string_view bytes_;
  const std::string& name_;
  std::size_t pos_ = 0;
  int line_ = 1;
};

std::uint8_t scale_to_8_bits(std::uint32_t v, std::uint32_t maxval) {
  // round(v * 255 / maxval) in integers: floor((2 * v * 255 + maxval) / (2 * maxval)).
  return std::uint8_t((2 * std::uint64_t(v) * 255 + maxval) / (2 * std::uint64_t(maxval)));
}

}  // namespace

namespace {

// The header: magic, width, height and maxval, each checked; `scan` is left after maxval.
struct PpmHeader {
  bool ascii;
  std::uint64_t width, height, maxval;
};

PpmHeader read_header(std::string_view bytes, PpmScanner& scan, const std::string& name) {
  if (bytes.size() < 2 || bytes[0] != 'P' || (bytes[1] != '3' && bytes[1] != '6')) {
    const bool other_netpbm =
        bytes.size() >= 2 && bytes[0] == 'P' && bytes[1] >= '1' && bytes[1] <= '7';
    throw InputError(name, 1,
                     other_netpbm ? "a netpbm format other than P3 or P6 (colour PPM); "
                                    "convert it to PNG or P6"
                                  : "not a PPM file (it does not start with P3 or P6)");
  }
  const bool ascii = bytes[1] == '3';
  scan.advance();
  scan.advance();
  if (!scan.at_end() && scan.peek() != '#' &&
      !std::isspace(static_cast<unsigned char>(scan.peek()))) {
    scan.fail("not a PPM file (the magic number P3 or P6 must be followed by whitespace)");
  }

  const std::uint64_t width = scan.read_number("width");
  const std::uint64_t height = scan.read_number("height");
  if (width == 0 || height == 0) {
    scan.fail("the image size is " + std::to_string(width) + "x" + std::to_string(height) +
              "; both must be at least 1");
  }
  if (width > max_image_side || height > max_image_side) {
    scan.fail("the image is " + std::to_string(width) + "x" + std::to_string(height) +
              " pixels; pipediff reads images of at most " + std::to_string(max_image_side) +
              " pixels a side: scale it down");
  }
  const std::uint64_t maxval = scan.read_number("maxval");
  if (maxval == 0 || maxval > 65535) {
    scan.fail("maxval " + std::to_string(maxval) + " is out of range; it must be 1 to 65535");
  }
  return {ascii, width, height, maxval};
}

}  // namespace

std::pair<int, int> ppm_size_from_memory(std::string_view bytes, const std::string& name) {
  PpmScanner scan(bytes, name);
  const PpmHeader header = read_header(bytes, scan, name);
  return {int(header.width), int(header.height)};
}

Image read_ppm_from_memory(std::string_view bytes, const std::string& name) {
  PpmScanner scan(bytes, name);
  const auto [ascii, width, height, maxval] = read_header(bytes, scan, name);

  const std::size_t sample_count = std::size_t(width) * height * 3;
  Image image;
  std::vector<std::uint8_t> samples;

  if (ascii) {
    // Each sample takes at least one byte: refuse a short file before allocating for it.
    if (bytes.size() - scan.pos() < sample_count) {
      scan.fail("the file is truncated: " + std::to_string(width) + "x" + std::to_string(height) +
                " needs " + std::to_string(sample_count) + " samples and the file is too short");
    }
    samples.resize(sample_count);
    int last_line = scan.line();  // a truncated body is reported at its last sample's line
    for (std::size_t i = 0; i < sample_count; ++i) {
      scan.skip_space_and_comments();
      if (scan.at_end()) {
        throw InputError(name, last_line,
                         "the file is truncated: expected " + std::to_string(sample_count) +
                             " samples, found " + std::to_string(i));
      }
      const std::uint64_t v = scan.read_number("sample");
      last_line = scan.line();
      if (v > maxval) {
        scan.fail("sample value " + std::to_string(v) + " is larger than maxval " +
                  std::to_string(maxval));
      }
      samples[i] = scale_to_8_bits(std::uint32_t(v), std::uint32_t(maxval));
    }
  } else {
    // Exactly one whitespace byte separates maxval from the binary data.
    if (scan.at_end()) scan.fail("the file ends after the header; the pixel data is missing");
    if (scan.peek() == '#') {
      scan.skip_space_and_comments();
    } else {
      scan.advance();
    }
    const std::size_t bytes_per_sample = maxval > 255 ? 2 : 1;
    const std::size_t needed = sample_count * bytes_per_sample;
    const std::size_t available = bytes.size() - std::min(scan.pos(), bytes.size());
    if (available < needed) {
      throw InputError(name, 0,
                       "the file is truncated: " + std::to_string(width) + "x" +
                           std::to_string(height) + " pixels need " + std::to_string(needed) +
                           " bytes of data, the file has " + std::to_string(available));
    }
    const auto* data = reinterpret_cast<const unsigned char*>(bytes.data() + scan.pos());
    samples.resize(sample_count);
    for (std::size_t i = 0; i < sample_count; ++i) {
      const std::uint32_t v =
          bytes_per_sample == 2 ? (std::uint32_t(data[2 * i]) << 8) | data[2 * i + 1] : data[i];
      if (v > maxval) {
        const std::size_t pixel = i / 3;
        throw InputError(name, 0,
                         "sample value " + std::to_string(v) + " at pixel (" +
                             std::to_string(pixel % width) + ", " + std::to_string(pixel / width) +
                             ") is larger than maxval " + std::to_string(maxval));
      }
      samples[i] = scale_to_8_bits(v, std::uint32_t(maxval));
    }
  }

  image = Image(int(width), int(height));
  for (std::size_t p = 0; p < image.pixels.size(); ++p) {
    image.pixels[p] = {samples[3 * p], samples[3 * p + 1], samples[3 * p + 2], 255};
  }
  return image;
}

Image read_ppm(const std::string& path) {
  return read_ppm_from_memory(read_input_file(path, "a PPM image"), path);
}

}  // namespace pipediff
