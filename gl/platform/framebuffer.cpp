// Framebuffer objects and readback. GL's rows start at the bottom; pipediff's at the top.
#include "platform/framebuffer.h"

#include <algorithm>

#include "base/error.h"

namespace pipediff {

Framebuffer::Framebuffer(const GlFunctions& gl, int width, int height, GLenum colour_format,
                         bool with_ids)
    : gl_(gl), width_(width), height_(height), colour_format_(colour_format), with_ids_(with_ids) {
  gl.GenFramebuffers(1, &framebuffer_);
  gl.BindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  gl.GenRenderbuffers(3, renderbuffers_);
  const GLenum formats[3] = {colour_format, GL_R32UI, GL_DEPTH_COMPONENT24};
  const GLenum attachments[3] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_DEPTH_ATTACHMENT};
  for (int i = 0; i < 3; ++i) {
    if (i == 1 && !with_ids) continue;
    gl.BindRenderbuffer(GL_RENDERBUFFER, renderbuffers_[i]);
    gl.RenderbufferStorage(GL_RENDERBUFFER, formats[i], width, height);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, attachments[i], GL_RENDERBUFFER, renderbuffers_[i]);
  }
  check_gl(gl, "glRenderbufferStorage");
  const GLenum status = gl.CheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    throw InputError("OpenGL", 0,
                     "the offscreen framebuffer is incomplete (status " + std::to_string(status) +
                         "); the driver cannot render " + std::to_string(width) + "x" +
                         std::to_string(height) + " offscreen: try a smaller --size");
  }
  const GLenum draw[2] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
  gl.DrawBuffers(with_ids ? 2 : 1, draw);
  // What the driver gave, not what was asked for.
  gl.GetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT,
                                         GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE, &depth_bits_);
  gl.Viewport(0, 0, width, height);
  check_gl(gl, "glDrawBuffers");
}

void Framebuffer::bind() const {
  gl_.BindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  gl_.Viewport(0, 0, width_, height_);
}

Framebuffer::~Framebuffer() {
  gl_.BindFramebuffer(GL_FRAMEBUFFER, 0);
  gl_.DeleteRenderbuffers(3, renderbuffers_);
  gl_.DeleteFramebuffers(1, &framebuffer_);
}

template <class T>
std::vector<T> Framebuffer::read_rows(GLenum attachment, GLenum format, GLenum type,
                                      int channels) const {
  std::vector<T> pixels(std::size_t(width_) * height_ * channels);
  gl_.BindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  if (attachment != GL_DEPTH_ATTACHMENT) gl_.ReadBuffer(attachment);
  gl_.PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl_.ReadPixels(0, 0, width_, height_, format, type, pixels.data());
  check_gl(gl_, "glReadPixels");
  // GL's rows go up from the bottom: turn them over in place.
  const std::size_t row = std::size_t(width_) * channels;
  for (int y = 0; y < height_ / 2; ++y) {
    std::swap_ranges(pixels.begin() + y * row, pixels.begin() + (y + 1) * row,
                     pixels.begin() + (height_ - 1 - y) * row);
  }
  return pixels;
}

std::vector<Rgba8> Framebuffer::read_colour() const {
  const bool integer = colour_format_ == GL_RGBA8UI;
  return read_rows<Rgba8>(GL_COLOR_ATTACHMENT0, integer ? GL_RGBA_INTEGER : GL_RGBA,
                          GL_UNSIGNED_BYTE, 1);
}

std::vector<std::uint32_t> Framebuffer::read_primitive_ids() const {
  return read_rows<std::uint32_t>(GL_COLOR_ATTACHMENT1, GL_RED_INTEGER, GL_UNSIGNED_INT, 1);
}

Frame Framebuffer::read_frame() const {
  Frame frame;
  frame.width = width_;
  frame.height = height_;
  frame.colour = read_colour();
  frame.depth = read_depth();
  if (with_ids_) frame.primitive = read_primitive_ids();
  return frame;
}

std::vector<float> Framebuffer::read_depth() const {
  return read_rows<float>(GL_DEPTH_ATTACHMENT, GL_DEPTH_COMPONENT, GL_FLOAT, 1);
}

}  // namespace pipediff
