// PNG encoding of our own pixels through libpng: 8-bit RGBA, zlib level 2 and the Up filter on
// every row. diff writes five pictures a run, the composite three frames wide; stb_image_write
// (zlib level 8, the best of five filters per row) took 5.3 of a 4K diff's 6.8 CPU seconds.
// Level 2 with Up is 5 to 7 times as fast, and its files are 8 to 15% smaller than stb's for
// the frames and the composite, within 2% either way for the heatmap and the mask.
#pragma once

#include <string>

#include "image/image.h"

namespace pipediff {

// The PNG file's bytes. Throws InputError naming `name` when the image is empty or its pixels
// do not match its size, or when libpng fails (out of memory).
std::string encode_png(ImageView image, const std::string& name);

}  // namespace pipediff
