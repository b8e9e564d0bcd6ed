// Pictures in and out: textures (PNG through stb_image; JPEG through libjpeg-turbo, as pipediff
// decodes it: stb_image's JPEG decoder rounds differently, by up to 3 steps on a quarter of the
// texels of assimp's spider; PPM, P3 and P6, read here, as stb_image has no P3) and the PNGs
// this renderer writes (stb_image_write).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace gl33 {

// RGBA, 8 bits a channel, rows from the top.
struct Picture {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;
};

// Throws Failure naming the file.
Picture read_picture(const std::string& path);
void write_png(const std::string& path, const Picture& picture);

}  // namespace gl33
