// gl-fixed: matrices, lights and materials, two passes (colour, then ids).
#include "fixed/gl_fixed.h"

#include <algorithm>
#include <cstddef>
#include <cstdio>
#include <limits>

#include "base/error.h"
#include "gl_scene.h"
#include "platform/frame_timer.h"
#include "scene/camera.h"

namespace pipediff {
namespace {

constexpr float four_pi = 4.0f * 3.14159265358979f;
constexpr float max_gl_shininess = 128.0f;  // GL 2.1's limit on GL_SHININESS

// GL_SHININESS for an MTL's Ns. Mesa's fixed-function program (ffvertex_prog.c) takes another
// path for a shininess of exactly 0: it replicates N.L into every input of LIT, so an attenuated
// light's highlight becomes (N.L)^(N.L) instead of 1. The smallest normal float keeps Mesa on
// the general path, where pow(N.H, 1e-38) is exactly 1 for any positive N.H in float and 0 at 0:
// the highlight of the lighting equation for n = 0 (reference/shading/lighting.cpp).
float gl_shininess(float ns) {
  return ns > 0.0f ? std::min(ns, max_gl_shininess) : std::numeric_limits<float>::min();
}

// GL_LIGHT0 .. for the scene's lights, the rest off (the context is shared: an earlier render
// may have turned them on).
void set_lights(const GlFunctions& gl, const Scene& scene, const PipelineRules& rules) {
  GLint max_lights = 8;
  gl.GetIntegerv(GL_MAX_LIGHTS, &max_lights);
  if (int(scene.lights.size()) > max_lights) {
    throw InputError("the scene has " + std::to_string(scene.lights.size()) +
                     " lights; fixed-function GL here has " + std::to_string(max_lights));
  }
  const float a = scene.settings.ambient;
  const GLfloat model_ambient[4] = {a, a, a, 1.0f};
  gl.LightModelfv(GL_LIGHT_MODEL_AMBIENT, model_ambient);
  gl.LightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);  // V towards the eye, as the notes
  gl.LightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);  // after texturing
  for (std::size_t i = 0; i < scene.lights.size(); ++i) {
    const Light& light = scene.lights[i];
    const GLenum id = GLenum(GL_LIGHT0 + i);
    const GLfloat position[4] = {light.position.x, light.position.y, light.position.z, 1.0f};
    const GLfloat colour[4] = {light.colour.r, light.colour.g, light.colour.b, 1.0f};
    const GLfloat none[4] = {0, 0, 0, 1};
    gl.Lightfv(id, GL_POSITION, position);  // world space: the modelview is the camera's
    gl.Lightfv(id, GL_DIFFUSE, colour);
    gl.Lightfv(id, GL_SPECULAR, colour);
    gl.Lightfv(id, GL_AMBIENT, none);
    // notes 5.1's S / (4 pi d^2) is GL attenuation with kc = kl = 0 and kq = 4 pi / S.
    const glm::vec3 k =
        rules.falloff == Falloff::gl_attenuation
            ? light.attenuation
            : glm::vec3(0.0f, 0.0f, light.strength > 0 ? four_pi / light.strength : 1e30f);
    gl.Lightf(id, GL_CONSTANT_ATTENUATION, k.x);
    gl.Lightf(id, GL_LINEAR_ATTENUATION, k.y);
    gl.Lightf(id, GL_QUADRATIC_ATTENUATION, k.z);
    gl.Enable(id);
  }
  for (GLint i = GLint(scene.lights.size()); i < max_lights; ++i) gl.Disable(GLenum(GL_LIGHT0 + i));
  check_gl(gl, "glLight");
}

// The vertex arrays, from the vertex buffer (offsets into GlVertex); colours from `colours`
// (the vertices' base colours, or the id pass's colours).
void set_arrays(const GlFunctions& gl, GLuint vertices, bool face_normals) {
  const GLsizei stride = sizeof(GlVertex);
  auto at = [](std::size_t offset) { return reinterpret_cast<const void*>(offset); };
  gl.BindBuffer(GL_ARRAY_BUFFER, vertices);
  gl.EnableClientState(GL_VERTEX_ARRAY);
  gl.VertexPointer(3, GL_FLOAT, stride, at(offsetof(GlVertex, position)));
  gl.EnableClientState(GL_NORMAL_ARRAY);
  gl.NormalPointer(GL_FLOAT, stride,
                   at(face_normals ? offsetof(GlVertex, face_normal) : offsetof(GlVertex, normal)));
  gl.EnableClientState(GL_COLOR_ARRAY);
  gl.ColorPointer(3, GL_FLOAT, stride, at(offsetof(GlVertex, base)));
  gl.EnableClientState(GL_TEXTURE_COORD_ARRAY);
  gl.TexCoordPointer(2, GL_FLOAT, stride, at(offsetof(GlVertex, uv)));
}

void clear(const GlFunctions& gl, glm::vec3 colour) {
  gl.ClearColor(colour.r, colour.g, colour.b, 1.0f);
  gl.ClearDepth(0.0);  // greater is nearer: start infinitely far
  gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

// Points as squares of glPointSize's side (GlScene::prepare), as GL's core profile (and gl-shader)
// draws every point, not GL 2.1's pixel that holds the point (llvmpipe/points.h).
void draw_lines_and_points(const GlFunctions& gl, const SceneGeometry& geometry) {
  gl.Enable(GL_POINT_SPRITE);
  for (const UnlitRun& run : geometry.unlit) {
    gl.DrawArrays(run.lines ? GL_LINES : GL_POINTS, run.first_vertex, run.vertex_count);
  }
  gl.Disable(GL_POINT_SPRITE);
}

// Each vertex's colour in the id pass: its triangle's id + 1 as four bytes (0 is the background).
std::vector<Rgba8> id_colours(const SceneGeometry& geometry) {
  std::vector<Rgba8> colours(geometry.vertices.size());
  for (std::size_t i = 0; i < colours.size(); ++i) {
    const std::uint32_t c = geometry.vertices[i].primitive + 1;
    colours[i] = {std::uint8_t(c), std::uint8_t(c >> 8), std::uint8_t(c >> 16),
                  std::uint8_t(c >> 24)};
  }
  return colours;
}

class GlFixedRenderer final : public Renderer {
 public:
  explicit GlFixedRenderer(std::string_view context)
      : Renderer(gl_fixed_capabilities()),
        scene_(context, GlProfile::compatibility_21, false, counts_) {
    scene_.gl().GenBuffers(1, &id_buffer_);
  }

  ~GlFixedRenderer() override {
    scene_.make_current();
    scene_.gl().DeleteBuffers(1, &id_buffer_);
  }

 private:
  void on_load(const Scene& scene) override {
    scene_.load();
    for (const Material& m : scene.materials) {
      if (capabilities().draws_shininess(m.shininess)) continue;
      char ns[32];
      std::snprintf(ns, sizeof ns, "%g", double(m.shininess));
      warn("gl-fixed: material '" + printable(m.name) + "' has Ns " + ns +
           "; fixed-function GL's GL_SHININESS goes to 128, so it is drawn with 128: use "
           "gl-shader to draw it as given");
    }
  }

  Frame draw(const Scene& scene, const RenderRequest& request) override {
    const GlFunctions& gl = scene_.gl();
    FrameTimer timer;
    if (scene_.prepare(scene, request, GL_RGBA8)) {
      const std::vector<Rgba8> colours = id_colours(scene_.geometry());
      gl.BindBuffer(GL_ARRAY_BUFFER, id_buffer_);
      gl.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(colours.size() * sizeof(Rgba8)), colours.data(),
                    GL_STATIC_DRAW);
      check_gl(gl, "glBufferData (ids)");
    }
    timer.lap("set-up");
    const PipelineRules& rules = request.rules;
    const SceneGeometry& geometry = scene_.geometry();
    const ClipMapping clip = clip_mapping(scene, request.width, request.height);

    gl.MatrixMode(GL_PROJECTION);
    const glm::mat4 projection = projection_matrix(clip);
    gl.LoadMatrixf(&projection[0][0]);
    gl.MatrixMode(GL_TEXTURE);
    gl.LoadIdentity();  // t = v: textures are uploaded bottom row first (scene_textures.cpp)
    gl.MatrixMode(GL_MODELVIEW);
    const glm::mat4 view = world_to_camera_matrix(scene.camera);  // notes 2.3 and 2.4
    gl.LoadMatrixf(&view[0][0]);
    check_gl(gl, "glLoadMatrixf");

    // Every state a draw depends on, set each frame: the context is shared.
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(GL_GREATER);
    gl.Disable(GL_DITHER);
    if (rules.faces == Faces::cull_back) {
      gl.Enable(GL_CULL_FACE);
    } else {
      gl.Disable(GL_CULL_FACE);
    }
    gl.PolygonMode(GL_FRONT_AND_BACK, request.wireframe ? GL_LINE : GL_FILL);
    const bool flat = request.shading == Shading::flat;
    gl.ShadeModel(flat ? GL_FLAT : GL_SMOOTH);

    // Pass 1: the picture.
    clear(gl, to_float(to_rgba8_truncate(scene.settings.background)));  // as cpu-raster fills it
    gl.Enable(GL_LIGHTING);
    gl.Enable(GL_NORMALIZE);
    set_lights(gl, scene, rules);
    gl.Enable(GL_COLOR_MATERIAL);  // the vertex colour (Kd times `v` colour) is the material's
    gl.ColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    set_arrays(gl, scene_.vertex_buffer(), flat);
    for (const MaterialRun& run : geometry.runs) {
      const Material& m = material_of(scene, run.material);
      const GLfloat specular[4] = {m.specular.r, m.specular.g, m.specular.b, 1.0f};
      gl.Materialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
      gl.Materialf(GL_FRONT_AND_BACK, GL_SHININESS, gl_shininess(m.shininess));
      if (m.diffuse_texture >= 0) {
        gl.Enable(GL_TEXTURE_2D);
        scene_.textures().bind(scene, m.diffuse_texture, rules.texture, m.clamp_texture);
      } else {
        gl.Disable(GL_TEXTURE_2D);
      }
      gl.DrawArrays(GL_TRIANGLES, run.first_triangle * 3, run.triangle_count * 3);
    }
    check_gl(gl, "glDrawArrays (colour pass)");
    // The OBJ lines and points: unlit, their colours interpolated along them (cpu_raster.cpp).
    gl.Disable(GL_LIGHTING);
    gl.Disable(GL_TEXTURE_2D);
    gl.ShadeModel(GL_SMOOTH);
    draw_lines_and_points(gl, geometry);
    check_gl(gl, "glDrawArrays (lines and points)");
    timer.draw(gl);
    Frame frame = scene_.target().read_frame();  // colour and depth; ids come from the second pass
    timer.lap("readback");

    // Pass 2: each triangle in a colour that encodes its id + 1 (0 is the background).
    clear(gl, glm::vec3(0.0f));
    gl.ClearColor(0, 0, 0, 0);
    gl.Clear(GL_COLOR_BUFFER_BIT);
    gl.Disable(GL_LIGHTING);
    gl.Disable(GL_TEXTURE_2D);
    gl.ShadeModel(GL_FLAT);
    gl.BindBuffer(GL_ARRAY_BUFFER, id_buffer_);
    gl.ColorPointer(4, GL_UNSIGNED_BYTE, sizeof(Rgba8), nullptr);
    for (const MaterialRun& run : geometry.runs) {
      gl.DrawArrays(GL_TRIANGLES, run.first_triangle * 3, run.triangle_count * 3);
    }
    draw_lines_and_points(gl, geometry);
    check_gl(gl, "glDrawArrays (id pass)");
    timer.draw(gl, "id draw");
    const std::vector<Rgba8> ids = scene_.target().read_colour();
    frame.primitive.resize(ids.size());
    for (std::size_t i = 0; i < ids.size(); ++i) {
      const std::uint32_t c = std::uint32_t(ids[i].r) | std::uint32_t(ids[i].g) << 8 |
                              std::uint32_t(ids[i].b) << 16 | std::uint32_t(ids[i].a) << 24;
      frame.primitive[i] = c == 0 ? Frame::no_primitive : c - 1;
    }
    frame.device = scene_.device();
    timer.lap("id readback");
    report_ = timer.line(name());
    return frame;
  }

  GlScene scene_;
  GLuint id_buffer_ = 0;  // the id pass's vertex colours
};

}  // namespace

const PipelineCapabilities& gl_fixed_capabilities() {
  // GL's value of every rule but the culling choices, falloff (the notes' inverse square is GL
  // attenuation with kq = 4 pi / S) and texture lookups (nearest is the same lookup both ways,
  // bilinear GL's own).
  static const PipelineCapabilities capabilities = [] {
    const RuleSupport rules = RuleSupport()
                                  .only(Coverage::pixel_centre)
                                  .only(Interpolation::perspective)
                                  .any(RuleId::near_plane)
                                  .only(DepthRule::window_z24)
                                  .any(RuleId::faces)
                                  .only(Specular::half_vector)
                                  .any(RuleId::falloff)
                                  .only(Ambient::add)
                                  .only(ColourOut::clamp_round_even)
                                  .any(RuleId::texture)
                                  .only(Lines::gl)
                                  .only(FlatPoint::provoking_vertex)
                                  .only(Transform::matrix)
                                  .any(RuleId::intersect);  // a ray caster's: nothing to follow
    return PipelineCapabilities{
        .pipeline = "gl-fixed",
        .description = "OpenGL 2.1 fixed function: glLight, glMaterial, glShadeModel",
        .shadings = {true, true, false},
        .shading_limit =
            "fixed-function GL lights vertices, not pixels: use --shading gouraud or gl-shader",
        .shadows_limit = "only cpu-ray casts shadows; gl-fixed lights every point from every light",
        .rules = rules,
        .gl_context = true,
        .max_shininess = max_gl_shininess,
    };
  }();
  return capabilities;
}

std::unique_ptr<Renderer> make_gl_fixed_renderer(std::string_view context) {
  return std::make_unique<GlFixedRenderer>(context);
}

}  // namespace pipediff
