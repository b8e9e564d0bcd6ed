// gl-shader: upload the scene's triangles, draw them per material, read the frame back.
#include "shader/gl_shader.h"

#include <cstddef>

#include "image/colour.h"
#include "platform/framebuffer.h"
#include "platform/gl_context.h"
#include "scene_geometry.h"
#include "scene_textures.h"
#include "shader/program.h"
#include "shader/shader_sources.h"

namespace pipediff {
namespace {

// GL objects of one render, released together.
struct Uploads {
  const GlFunctions& gl;
  GLuint vertex_array = 0, vertex_buffer = 0;
  ~Uploads() {
    gl.DeleteBuffers(1, &vertex_buffer);
    gl.DeleteVertexArrays(1, &vertex_array);
  }
};

void upload_vertices(Uploads& up, const SceneGeometry& geometry) {
  const GlFunctions& gl = up.gl;
  gl.GenVertexArrays(1, &up.vertex_array);
  gl.BindVertexArray(up.vertex_array);
  gl.GenBuffers(1, &up.vertex_buffer);
  gl.BindBuffer(GL_ARRAY_BUFFER, up.vertex_buffer);
  gl.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(geometry.vertices.size() * sizeof(GlVertex)),
                geometry.vertices.data(), GL_STATIC_DRAW);
  struct Attribute {
    GLint size;
    std::size_t offset;
  };
  const Attribute attributes[] = {
      {3, offsetof(GlVertex, position)},    {3, offsetof(GlVertex, normal)},
      {3, offsetof(GlVertex, face_normal)}, {3, offsetof(GlVertex, centroid)},
      {2, offsetof(GlVertex, uv)},          {3, offsetof(GlVertex, base)}};
  for (GLuint i = 0; i < 6; ++i) {
    gl.EnableVertexAttribArray(i);
    gl.VertexAttribPointer(i, attributes[i].size, GL_FLOAT, GL_FALSE, sizeof(GlVertex),
                           reinterpret_cast<const void*>(attributes[i].offset));
  }
  gl.EnableVertexAttribArray(6);
  gl.VertexAttribIPointer(6, 1, GL_UNSIGNED_INT, sizeof(GlVertex),
                          reinterpret_cast<const void*>(offsetof(GlVertex, primitive)));
  check_gl(gl, "glBufferData (vertices)");
}

Frame render_gl_shader(const Scene& scene, const RenderRequest& request,
                       std::string_view platform) {
  const auto context = create_gl_context(platform, GlProfile::core_33);
  const GlFunctions& gl = context->gl();
  const PipelineRules& rules = request.rules;
  const SceneGeometry geometry = build_scene_geometry(scene, rules.near_plane);
  const ClipMapping clip = clip_mapping(scene, request.width, request.height);

  const Framebuffer target(gl, request.width, request.height, GL_RGBA8UI, true);
  Uploads uploads{gl};
  SceneTextures textures(gl, scene, rules.texture);
  if (!geometry.vertices.empty()) upload_vertices(uploads, geometry);

  const Program program(
      gl, shader_sources::raster_vert, shader_sources::raster_frag, "",
      {"position", "normal", "face_normal", "face_centre", "uv", "base", "primitive_id"});
  program.use();
  program.set_lighting(scene, rules);
  program.set("camera_position", scene.camera.position);
  gl.UniformMatrix3fv(program.uniform("orientation"), 1, GL_FALSE, &scene.camera.orientation[0][0]);
  program.set("focal_length", clip.focal_length);
  program.set("pixel_scale", clip.k);
  program.set("viewport", clip.viewport);
  program.set("depth_ab", glm::vec2(clip.depth_a, clip.depth_b));
  program.set("matrix_transform", rules.transform == Transform::matrix ? 1 : 0);
  const glm::mat4 mvp = model_view_projection(scene, clip);
  gl.UniformMatrix4fv(program.uniform("model_view_projection"), 1, GL_FALSE, &mvp[0][0]);
  program.set("shading", int(request.shading));
  program.set("affine", rules.interpolation == Interpolation::affine ? 1 : 0);
  program.set("flat_at_vertex", rules.flat == FlatPoint::provoking_vertex ? 1 : 0);
  program.set("clamp_per_vertex", rules.colour_out == ColourOut::clamp_round_even ? 1 : 0);
  program.set("colour_rule", rules.colour_out == ColourOut::clamp_round_even ? 1 : 0);
  program.set("texture_rule", int(rules.texture));
  program.set("diffuse_texture", 0);
  check_gl(gl, "glUniform");

  const Rgba8 bg = to_rgba8_truncate(scene.settings.background);
  const GLuint clear_colour[4] = {bg.r, bg.g, bg.b, 255};
  const GLuint clear_id[4] = {Frame::no_primitive, 0, 0, 0};
  gl.ClearBufferuiv(GL_COLOR, 0, clear_colour);
  gl.ClearBufferuiv(GL_COLOR, 1, clear_id);
  gl.ClearDepth(0.0);  // greater is nearer: start infinitely far
  gl.Clear(GL_DEPTH_BUFFER_BIT);
  gl.Enable(GL_DEPTH_TEST);
  gl.DepthFunc(GL_GREATER);
  if (rules.faces == Faces::cull_back) gl.Enable(GL_CULL_FACE);  // counter-clockwise is front
  gl.PolygonMode(GL_FRONT_AND_BACK, request.wireframe ? GL_LINE : GL_FILL);
  check_gl(gl, "clearing and state");

  for (const MaterialRun& run : geometry.runs) {
    const Material& material =
        run.material >= 0 ? scene.materials[run.material] : default_material();
    program.set("shininess", material.shininess);
    program.set("material_specular", material.specular);
    const bool textured = material.diffuse_texture >= 0;
    program.set("has_texture", textured ? 1 : 0);
    if (textured) textures.bind(material.diffuse_texture);
    gl.DrawArrays(GL_TRIANGLES, run.first_triangle * 3, run.triangle_count * 3);
  }
  check_gl(gl, "glDrawArrays");

  Frame frame = target.read_frame();
  frame.device = context->device();
  return frame;
}

class GlShaderRenderer final : public Renderer {
 public:
  explicit GlShaderRenderer(std::string_view context)
      : Renderer(gl_shader_capabilities()), context_(context) {}

 private:
  void on_load(const Scene&) override {}
  Frame draw(const Scene& scene, const RenderRequest& request) override {
    return render_gl_shader(scene, request, context_);
  }
  std::string context_;
};

}  // namespace

const PipelineCapabilities& gl_shader_capabilities() {
  static const PipelineCapabilities capabilities = {
      .pipeline = "gl-shader",
      .description = "OpenGL 3.3 core, GLSL: the notes' projection, Gouraud and Phong",
      .shadows_limit = "only cpu-ray casts shadows; gl-shader lights every point from every light",
      .rules = RuleSupport::everything()
                   .only(Coverage::pixel_centre)
                   .only(DepthRule::window_z24)
                   .only(Lines::gl),
      .gl_context = true,
  };
  return capabilities;
}

std::unique_ptr<Renderer> make_gl_shader_renderer(std::string_view context) {
  return std::make_unique<GlShaderRenderer>(context);
}

}  // namespace pipediff
