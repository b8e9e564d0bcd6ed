// GlScene: what both GL renderers keep across renders. Their context (shared with every other
// renderer of the same platform and profile), a framebuffer of the last size asked for, the
// scene's triangles in a vertex buffer (rebuilt only when the near rule drops other triangles)
// and its textures (uploaded once). Every GL call of a renderer goes through the context this
// makes current.
#pragma once

#include <memory>
#include <optional>
#include <string_view>
#include <vector>

#include "pipeline/renderer.h"
#include "platform/framebuffer.h"
#include "platform/gl_context.h"
#include "scene_geometry.h"
#include "scene_textures.h"

namespace pipediff {

class GlScene {
 public:
  // Takes the shared context of `platform` and `profile` (InputError when there is none).
  // The framebuffer has a primitive-id attachment or not. `counts` is the renderer's, to count
  // what is set up.
  GlScene(std::string_view platform, GlProfile profile, bool with_ids, SetupCounts& counts);
  ~GlScene();
  GlScene(const GlScene&) = delete;
  GlScene& operator=(const GlScene&) = delete;

  const GlFunctions& gl() const { return context_->gl(); }
  const DeviceInfo& device() const { return context_->device(); }
  void make_current() const { context_->make_current(); }

  // A new scene: its triangles and textures are built on the next prepare.
  void load();

  // Before a frame: the context current, a framebuffer of the request's size and of
  // `colour_format` (GL_RGBA8 or GL_RGBA8UI) bound, and the triangles the near rule keeps in
  // vertex_buffer(). True when the buffer was refilled.
  bool prepare(const Scene& scene, const RenderRequest& request, GLenum colour_format);

  const Framebuffer& target() const { return *target_; }
  const SceneGeometry& geometry() const { return geometry_; }
  GLuint vertex_buffer() const { return vertex_buffer_; }
  SceneTextures& textures() { return textures_; }

 private:
  std::shared_ptr<GlContext> context_;  // first: destroyed last, after every object in it
  SetupCounts& counts_;
  bool with_ids_;
  // glPointSize for the request's OBJ points; InputError beyond the context's range.
  void set_point_size(const RenderRequest& request) const;

  std::optional<Framebuffer> target_;
  SceneGeometry geometry_;
  std::optional<std::vector<bool>> culled_;  // what geometry_ leaves out; none before the first
  GLuint vertex_buffer_ = 0;
  SceneTextures textures_;
};

}  // namespace pipediff
