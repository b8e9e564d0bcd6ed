// The PNG and JPEG decoders: libpng and libjpeg-turbo, both fuzzed continuously upstream (OSS-
// Fuzz). Not stb_image: Debian 12's reads out of bounds on a truncated progressive JPEG
// (fuzz/regressions/image/), and it is not meant for files from strangers. Each reads the size
// from the header and refuses an absurd one before anything is allocated; every failure is an
// InputError naming the file and the library's reason.
#pragma once

#include <string>

#include "image/image.h"

namespace pipediff {

ImageSize png_size(const std::string& bytes, const std::string& path);
Image decode_png(const std::string& bytes, const std::string& path);

ImageSize jpeg_size(const std::string& bytes, const std::string& path);
Image decode_jpeg(const std::string& bytes, const std::string& path);

// Throws InputError when a side is not 1 to max_image_side pixels.
void check_decoded_size(const std::string& path, long long width, long long height);

}  // namespace pipediff
