// PPM reading (P3 ASCII and P6 binary, any maxval 1..65535, `#` comments), plus the whole-file
// reader every loader shares so a missing file, a directory or an unreadable file reads the same.
#pragma once

#include <string>
#include <string_view>
#include <utility>

#include "image/image.h"

namespace pipediff {

// Larger images on a side are refused as absurd (a corrupt header, not a real picture).
constexpr int max_image_side = 16384;

// The largest file any loader reads (models, materials, images, scenes): read whole, and an
// index or a size past it would not fit the int that holds it.
constexpr long long max_input_file_bytes = 2ll << 30;

// The whole file as bytes. Throws InputError(path, 0, ...) when it is missing, a directory or
// unreadable; `kind` names what was expected ("an image", "an OBJ file") in the message.
std::string read_file_bytes(const std::string& path, std::string_view kind);

// Samples are scaled to 8 bits as round(v * 255 / maxval); alpha is 255. Throws InputError
// naming the file (and the header or P3 line) when the file is malformed.
Image read_ppm(const std::string& path);
Image read_ppm_from_memory(std::string_view bytes, const std::string& name);
// Width and height from the header alone (checked as read_ppm checks them).
std::pair<int, int> ppm_size_from_memory(std::string_view bytes, const std::string& name);

}  // namespace pipediff
