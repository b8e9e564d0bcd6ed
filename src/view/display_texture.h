// An image on the window's own GL context, for Dear ImGui to draw: magnified nearest-neighbour
// (each pixel a sharp square at any zoom), minified linearly.
#pragma once

#include <cstdint>

#include "image/image.h"

namespace pipediff {

class DisplayTexture {
 public:
  DisplayTexture() = default;
  ~DisplayTexture();
  DisplayTexture(const DisplayTexture&) = delete;
  DisplayTexture& operator=(const DisplayTexture&) = delete;

  // Uploads `image` (top row first), reallocating only when the size changes.
  void upload(const Image& image);
  void upload(int width, int height, const Rgba8* pixels);

  bool empty() const { return width_ == 0; }
  int width() const { return width_; }
  int height() const { return height_; }
  // As Dear ImGui names a texture.
  void* id() const { return reinterpret_cast<void*>(std::uintptr_t(texture_)); }

 private:
  unsigned texture_ = 0;
  int width_ = 0, height_ = 0;
};

}  // namespace pipediff
