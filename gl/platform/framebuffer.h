// Framebuffer: the offscreen target every GL renderer draws into, read back with pipediff's
// top-left origin. Colour RGBA8 (normalised: GL converts the fragment's colour to bytes) or
// RGBA8UI (the shader writes the bytes itself), an optional R32UI primitive-id attachment, and a
// 24-bit depth buffer.
#pragma once

#include <cstdint>
#include <vector>

#include "image/colour.h"
#include "pipeline/frame.h"
#include "platform/gl_functions.h"

namespace pipediff {

class Framebuffer {
 public:
  Framebuffer(const GlFunctions& gl, int width, int height, GLenum colour_format, bool with_ids);
  ~Framebuffer();
  Framebuffer(const Framebuffer&) = delete;
  Framebuffer& operator=(const Framebuffer&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }
  int depth_bits() const { return depth_bits_; }
  GLenum colour_format() const { return colour_format_; }
  // Binds it for drawing, with a viewport of its size (both are context state, which other
  // renderers sharing the context change).
  void bind() const;
  std::vector<Rgba8> read_colour() const;
  std::vector<std::uint32_t> read_primitive_ids() const;  // attachment 1
  std::vector<float> read_depth() const;                  // window z in [0, 1]

  // Colour, depth and (when the framebuffer has them) primitive ids, as a Frame.
  Frame read_frame() const;

 private:
  template <class T>
  std::vector<T> read_rows(GLenum attachment, GLenum format, GLenum type, int channels) const;

  const GlFunctions& gl_;
  int width_, height_;
  GLenum colour_format_;
  bool with_ids_;
  GLuint framebuffer_ = 0;
  GLuint renderbuffers_[3] = {0, 0, 0};  // colour, ids, depth
  int depth_bits_ = 0;
};

}  // namespace pipediff
