// gl-shader: the scene's triangles in a vertex buffer, a program per rule variant, drawn per
// material into the framebuffer and read back.
#include "shader/gl_shader.h"

#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "gl_scene.h"
#include "image/colour.h"
#include "pipeline/eye_space.h"
#include "platform/frame_timer.h"
#include "scene/camera.h"
#include "shader/program.h"
#include "shader/shader_sources.h"
#include "shader/vertex_layout.h"

namespace pipediff {
namespace {

// The defines of raster.vert and raster.frag (and lighting.glsl) for one request: its shading
// mode and the rules the shaders follow (all but the interpolation rule, a uniform: see
// raster.vert), and UNLIT 1 for the OBJ lines and points. One program is compiled per set.
std::string program_defines(const RenderRequest& request, bool unlit) {
  const PipelineRules& rules = request.rules;
  auto define = [](const char* name, int value) {
    return std::string("#define ") + name + " " + std::to_string(value) + "\n";
  };
  return define("SHADING", int(request.shading)) +
         define("MATRIX_TRANSFORM", rules.transform == Transform::matrix) +
         define("FLAT_AT_VERTEX", rules.flat == FlatPoint::provoking_vertex) +
         define("CLAMP_PER_VERTEX", rules.colour_out == ColourOut::clamp_round_even) +
         define("COLOUR_RULE", int(rules.colour_out)) + define("TEXTURE_RULE", int(rules.texture)) +
         define("UNLIT", unlit) + lighting_defines(rules);
}

std::vector<const char*> vertex_attribute_names() {
  std::vector<const char*> names;
  for (const VertexAttribute& attribute : vertex_attributes) names.push_back(attribute.name);
  return names;
}

void describe_vertices(const GlFunctions& gl) {
  GLuint location = 0;
  for (const VertexAttribute& attribute : vertex_attributes) {
    const void* offset = reinterpret_cast<const void*>(attribute.offset);
    gl.EnableVertexAttribArray(location);
    if (attribute.integer) {
      gl.VertexAttribIPointer(location, attribute.size, GL_UNSIGNED_INT, sizeof(GlVertex), offset);
    } else {
      gl.VertexAttribPointer(location, attribute.size, GL_FLOAT, GL_FALSE, sizeof(GlVertex),
                             offset);
    }
    ++location;
  }
  check_gl(gl, "glVertexAttribPointer");
}

class GlShaderRenderer final : public Renderer {
 public:
  explicit GlShaderRenderer(std::string_view context)
      : Renderer(gl_shader_capabilities()), scene_(context, GlProfile::core_33, true, counts_) {
    const GlFunctions& gl = scene_.gl();
    gl.GenVertexArrays(1, &vertex_array_);
    gl.BindVertexArray(vertex_array_);
    gl.BindBuffer(GL_ARRAY_BUFFER, scene_.vertex_buffer());
    describe_vertices(gl);
  }

  ~GlShaderRenderer() override {
    scene_.make_current();
    programs_.clear();
    scene_.gl().DeleteVertexArrays(1, &vertex_array_);
  }

 private:
  void on_load(const Scene&) override { scene_.load(); }

  const Program& program_for(const RenderRequest& request, bool unlit) {
    const std::string defines = program_defines(request, unlit);
    auto [it, added] = programs_.try_emplace(defines);
    if (added) {
      try {
        it->second = std::make_unique<Program>(scene_.gl(), shader_sources::raster_vert,
                                               shader_sources::raster_frag, defines,
                                               vertex_attribute_names());
      } catch (...) {
        programs_.erase(it);
        throw;
      }
      ++counts_.programs;
    }
    return *it->second;
  }

  // The program for the triangles (or the lines and points), in use with this frame's uniforms.
  const Program& use_program(const Scene& scene, const RenderRequest& request, bool unlit) {
    const GlFunctions& gl = scene_.gl();
    const ClipMapping clip = clip_mapping(scene, request.width, request.height);
    const Program& program = program_for(request, unlit);
    program.use();
    // Lit in world space, or in GL's eye coordinates under transform=matrix (raster.vert).
    const glm::mat4 world_to_eye = world_to_camera_matrix(scene.camera);
    if (request.rules.transform == Transform::matrix) {
      program.set_lighting(eye_lights(scene.lights, world_to_eye), glm::vec3(0.0f),
                           scene.settings.ambient);
    } else {
      program.set_lighting(scene.lights, scene.camera.position, scene.settings.ambient);
    }
    gl.UniformMatrix4fv(program.uniform("model_view"), 1, GL_FALSE, &world_to_eye[0][0]);
    const glm::mat3 normal_matrix = eye_normal_matrix(world_to_eye);
    gl.UniformMatrix3fv(program.uniform("normal_matrix"), 1, GL_FALSE, &normal_matrix[0][0]);
    program.set("camera_position", scene.camera.position);
    gl.UniformMatrix3fv(program.uniform("orientation"), 1, GL_FALSE,
                        &scene.camera.orientation[0][0]);
    program.set("focal_length", clip.focal_length);
    program.set("pixel_scale", clip.k);
    program.set("viewport", clip.viewport);
    program.set("depth_ab", glm::vec2(clip.depth_a, clip.depth_b));
    const glm::mat4 mvp = model_view_projection(scene, clip);
    gl.UniformMatrix4fv(program.uniform("model_view_projection"), 1, GL_FALSE, &mvp[0][0]);
    program.set("diffuse_texture", 0);
    program.set("affine", request.rules.interpolation == Interpolation::affine ? 1 : 0);
    check_gl(gl, "glUniform");
    return program;
  }

  Frame draw(const Scene& scene, const RenderRequest& request) override {
    const PipelineRules& rules = request.rules;
    // GL's own conversion to bytes where the colour rule is GL's (round to nearest, on a
    // normalised attachment); the notes' truncation only the shader can do, into integers.
    const bool gl_converts = rules.colour_out == ColourOut::clamp_round_even;
    FrameTimer timer;
    scene_.prepare(scene, request, gl_converts ? GL_RGBA8 : GL_RGBA8UI);
    const GlFunctions& gl = scene_.gl();
    timer.lap("set-up");

    const Rgba8 bg = to_rgba8_truncate(scene.settings.background);  // as cpu-raster fills it
    if (gl_converts) {
      const glm::vec3 c = to_float(bg);  // converts back to the same bytes
      const GLfloat clear_colour[4] = {c.r, c.g, c.b, 1.0f};
      gl.ClearBufferfv(GL_COLOR, 0, clear_colour);
    } else {
      const GLuint clear_colour[4] = {bg.r, bg.g, bg.b, 255};
      gl.ClearBufferuiv(GL_COLOR, 0, clear_colour);
    }
    const GLuint clear_id[4] = {Frame::no_primitive, 0, 0, 0};
    gl.ClearBufferuiv(GL_COLOR, 1, clear_id);
    gl.ClearDepth(0.0);  // greater is nearer: start infinitely far
    gl.Clear(GL_DEPTH_BUFFER_BIT);
    // Every state a draw depends on, set each frame: the context is shared.
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(GL_GREATER);
    if (rules.faces == Faces::cull_back) {
      gl.Enable(GL_CULL_FACE);  // counter-clockwise is front
    } else {
      gl.Disable(GL_CULL_FACE);
    }
    gl.PolygonMode(GL_FRONT_AND_BACK, request.wireframe ? GL_LINE : GL_FILL);
    gl.BindVertexArray(vertex_array_);
    gl.ActiveTexture(GL_TEXTURE0);
    check_gl(gl, "clearing and state");

    const Program& program = use_program(scene, request, false);
    timer.lap("programs");
    for (const MaterialRun& run : scene_.geometry().runs) {
      const Material& material = material_of(scene, run.material);
      program.set("shininess", material.shininess);
      program.set("material_specular", material.specular);
      const bool textured = material.diffuse_texture >= 0;
      program.set("has_texture", textured ? 1 : 0);
      program.set("clamp_texture", material.clamp_texture ? 1 : 0);
      if (textured) {
        scene_.textures().bind(scene, material.diffuse_texture, rules.texture,
                               material.clamp_texture);
      }
      gl.DrawArrays(GL_TRIANGLES, run.first_triangle * 3, run.triangle_count * 3);
    }
    check_gl(gl, "glDrawArrays");
    if (!scene_.geometry().unlit.empty()) {
      const Program& unlit = use_program(scene, request, true);
      unlit.set("has_texture", 0);
      for (const UnlitRun& run : scene_.geometry().unlit) {
        gl.DrawArrays(run.lines ? GL_LINES : GL_POINTS, run.first_vertex, run.vertex_count);
      }
      check_gl(gl, "glDrawArrays (lines and points)");
    }
    timer.draw(gl);

    Frame frame = scene_.target().read_frame();
    frame.device = scene_.device();
    timer.lap("readback");
    report_ = timer.line(name());
    return frame;
  }

  GlScene scene_;
  GLuint vertex_array_ = 0;
  std::map<std::string, std::unique_ptr<Program>> programs_;  // by their defines
};

}  // namespace

const PipelineCapabilities& gl_shader_capabilities() {
  static const PipelineCapabilities capabilities = {
      .pipeline = "gl-shader",
      .description = "OpenGL 3.3 core, GLSL: the notes' projection, Gouraud and Phong",
      .shadows_limit = "only cpu-ray casts shadows; gl-shader lights every point from every light",
      // GL decides coverage, depth and lines itself; the shaders make every other choice.
      .rules = RuleSupport()
                   .only(Coverage::pixel_centre)
                   .any(RuleId::interpolation)  // the weight trick of raster.vert
                   .any(RuleId::near_plane)     // culled in scene_geometry, or GL clips
                   .only(DepthRule::window_z24)
                   .any(RuleId::faces)
                   .any(RuleId::specular)  // lighting.glsl
                   .any(RuleId::falloff)
                   .any(RuleId::ambient)
                   .any(RuleId::colour_out)
                   .any(RuleId::texture)  // raster.frag
                   .only(Lines::gl)
                   .any(RuleId::flat)
                   .any(RuleId::transform)   // raster.vert
                   .any(RuleId::intersect),  // a ray caster's: nothing to follow
      .gl_context = true,
  };
  return capabilities;
}

std::unique_ptr<Renderer> make_gl_shader_renderer(std::string_view context) {
  return std::make_unique<GlShaderRenderer>(context);
}

}  // namespace pipediff
