// PPM reading (P3 ASCII and P6 binary, any maxval 1..65535, `#` comments).
#pragma once

#include <string>
#include <string_view>
#include <utility>

#include "image/image.h"

namespace pipediff {

// Larger images on a side are refused from the header, before anything is allocated.
constexpr int max_image_side = 16384;

// Samples are scaled to 8 bits as round(v * 255 / maxval); alpha is 255. Throws InputError
// naming the file (and the header or P3 line) when the file is malformed.
Image read_ppm(const std::string& path);
Image read_ppm_from_memory(std::string_view bytes, const std::string& name);
// Width and height from the header alone (checked as read_ppm checks them).
std::pair<int, int> ppm_size_from_memory(std::string_view bytes, const std::string& name);

}  // namespace pipediff
