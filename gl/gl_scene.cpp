// Keeping a GL renderer's context, framebuffer, vertex buffer and textures across renders.
#include "gl_scene.h"

#include <string>

#include "base/error.h"
#include "pipeline/near_cull.h"

namespace pipediff {

GlScene::GlScene(std::string_view platform, GlProfile profile, bool with_ids, SetupCounts& counts)
    : context_(shared_gl_context(platform, profile)),
      counts_(counts),
      with_ids_(with_ids),
      textures_(context_->gl(), counts.texture_uploads) {
  ++counts_.contexts;
  gl().GenBuffers(1, &vertex_buffer_);
  check_gl(gl(), "glGenBuffers");
}

GlScene::~GlScene() {
  make_current();
  textures_.clear();
  target_.reset();
  gl().DeleteBuffers(1, &vertex_buffer_);
}

void GlScene::load() {
  make_current();
  textures_.clear();
  culled_.reset();
  geometry_ = {};
}

bool GlScene::prepare(const Scene& scene, const RenderRequest& request, GLenum colour_format) {
  make_current();
  if (!target_ || target_->width() != request.width || target_->height() != request.height ||
      target_->colour_format() != colour_format) {
    target_.reset();  // release the old one's memory first
    target_.emplace(gl(), request.width, request.height, colour_format, with_ids_);
    ++counts_.framebuffers;
  }
  target_->bind();
  set_point_size(request);
  std::vector<bool> culled = triangles_culled_by_near_rule(scene, request.rules.near_plane);
  if (culled_ && *culled_ == culled) return false;
  geometry_ = build_scene_geometry(scene, culled);
  culled_ = std::move(culled);
  gl().BindBuffer(GL_ARRAY_BUFFER, vertex_buffer_);
  gl().BufferData(GL_ARRAY_BUFFER, GLsizeiptr(geometry_.vertices.size() * sizeof(GlVertex)),
                  geometry_.vertices.data(), GL_STATIC_DRAW);
  check_gl(gl(), "glBufferData (vertices)");
  ++counts_.geometry_builds;
  return true;
}

void GlScene::set_point_size(const RenderRequest& request) const {
  // GL draws a point as a square of this side about it (GL 4.6, 14.4), the fixed-function
  // pipeline too with GL_POINT_SPRITE on (gl_fixed.cpp).
  const int size = point_pixels(request);
  GLfloat range[2] = {1.0f, 1.0f};
  gl().GetFloatv(GL_POINT_SIZE_RANGE, range);
  if (float(size) > range[1]) {
    throw InputError("point size " + std::to_string(size) + " is beyond this GL's largest, " +
                     std::to_string(int(range[1])) + ": give a smaller --point-size");
  }
  gl().PointSize(GLfloat(size));
  check_gl(gl(), "glPointSize");
}

}  // namespace pipediff
