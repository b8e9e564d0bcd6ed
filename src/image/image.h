// Image: 8-bit RGBA pixels, row-major with a top-left origin (row 0 is the top of the picture).
// Loading: PNG and JPEG (decoders.h), PPM P3 and P6 (our own reader: comments, any maxval).
// Saving: PNG (png_encoder.h), written to a temporary name and renamed so no half-written file
// is left.
#pragma once

#include <string>
#include <vector>

#include "image/colour.h"

namespace pipediff {

class OutputFolder;

struct Image {
  int width = 0;
  int height = 0;
  std::vector<Rgba8> pixels;  // width * height, row 0 at the top

  Image() = default;
  Image(int w, int h, Rgba8 fill = {}) : width(w), height(h), pixels(std::size_t(w) * h, fill) {}
  Rgba8& at(int x, int y) { return pixels[std::size_t(y) * width + x]; }
  const Rgba8& at(int x, int y) const { return pixels[std::size_t(y) * width + x]; }
};

// Pixels someone else owns (an Image, a Frame's colour), laid out as Image's: saved or drawn
// from without a copy.
struct ImageView {
  int width = 0;
  int height = 0;
  const Rgba8* pixels = nullptr;  // width * height, row 0 at the top
  std::size_t size = 0;           // pixels held, checked against width * height

  ImageView() = default;
  ImageView(const Image& image)  // NOLINT: implicit, so an Image goes wherever a view does
      : width(image.width),
        height(image.height),
        pixels(image.pixels.data()),
        size(image.pixels.size()) {}
  ImageView(int w, int h, const std::vector<Rgba8>& p)
      : width(w), height(h), pixels(p.data()), size(p.size()) {}
};

// Throws InputError naming the file when it is missing, a directory, unreadable or malformed.
Image load_image(const std::string& path);
// The same on the bytes of a file; `name` is the file in messages.
Image load_image_from_memory(const std::string& bytes, const std::string& name);

// Width and height from the header alone, checked as load_image checks them.
struct ImageSize {
  int width = 0, height = 0;
};
ImageSize read_image_size(const std::string& path);

// Throws InputError naming the file when it cannot be written (output_file.h: a device or a
// symbolic link is written through, "-" is standard output).
void save_png(const std::string& path, ImageView image);
// Into an output folder, before its commit (output_folder.h).
void save_png(const OutputFolder& folder, std::string_view name, ImageView image);

}  // namespace pipediff
