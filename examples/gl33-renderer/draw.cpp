// The GL side: programs, vertex array, textures, framebuffer, the draw and the readback.
#define GL_GLEXT_PROTOTYPES
#include "draw.h"

#include <GL/glcorearb.h>

#include <algorithm>
#include <cstddef>
#include <map>
#include <string>

#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include "failure.h"
#include "shader_sources.h"

namespace gl33 {
namespace {

void check(const char* where) {
  if (const GLenum error = glGetError(); error != GL_NO_ERROR)
    throw Failure(std::string("OpenGL error ") + std::to_string(error) + " in " + where);
}

// The export's choices as the shaders' defines.
std::string defines(const Export& scene, bool unlit) {
  const Lighting& l = scene.lighting;
  auto define = [](const char* name, int value) {
    return std::string("#define ") + name + " " + std::to_string(value) + "\n";
  };
  return define("SHADING", int(scene.shading)) + define("FLAT_AT_VERTEX", l.flat_at_vertex) +
         define("CLAMP_PER_VERTEX", l.clamp_per_vertex) +
         define("INTEGER_COLOUR", !l.clamp_per_vertex) + define("HALF_VECTOR", l.half_vector) +
         define("ATTENUATION", l.attenuation) + define("AMBIENT_ADDED", l.ambient_added) +
         define("NOTES_TEXEL", l.texture == TextureLookup::notes_nearest) +
         define("EYE_SPACE", l.eye_space) + define("UNLIT", unlit);
}

GLuint compile(GLenum stage, const std::string& source) {
  const GLuint shader = glCreateShader(stage);
  const char* text = source.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[1024] = {};
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    std::string line(log);
    std::replace(line.begin(), line.end(), '\n', ' ');
    throw Failure(std::string(stage == GL_VERTEX_SHADER ? "vertex" : "fragment") +
                  " shader does not compile: " + line);
  }
  return shader;
}

const char* const attributes[] = {"position", "normal", "face_normal", "face_centre",
                                  "texcoord", "base",   "face_base",   "id"};

class Program {
 public:
  explicit Program(const std::string& defines) {
    const std::string head = "#version 330 core\n" + defines + shader_sources::lighting_glsl;
    const GLuint vertex = compile(GL_VERTEX_SHADER, head + shader_sources::scene_vert);
    const GLuint fragment = compile(GL_FRAGMENT_SHADER, head + shader_sources::scene_frag);
    id_ = glCreateProgram();
    glAttachShader(id_, vertex);
    glAttachShader(id_, fragment);
    for (GLuint i = 0; i < 8; ++i) glBindAttribLocation(id_, i, attributes[i]);
    glLinkProgram(id_);
    glDeleteShader(vertex);
    glDeleteShader(fragment);
    GLint ok = GL_FALSE;
    glGetProgramiv(id_, GL_LINK_STATUS, &ok);
    if (!ok) throw Failure("the shaders do not link");
  }
  ~Program() { glDeleteProgram(id_); }
  Program(const Program&) = delete;
  Program& operator=(const Program&) = delete;

  GLint at(const char* name) const { return glGetUniformLocation(id_, name); }

  // Every uniform but the material's.
  void use(const Export& scene) const {
    glUseProgram(id_);
    glUniformMatrix4fv(at("world_to_clip"), 1, GL_FALSE, &scene.world_to_clip[0][0]);
    glUniform1i(at("affine"), scene.lighting.perspective ? 0 : 1);
    // Lit in eye coordinates as fixed-function GL lights (the transform rule's matrix): the
    // vertices, normals and lights there by GL_MODELVIEW, the eye at the origin.
    const bool eye_space = scene.lighting.eye_space;
    const glm::mat4& view = scene.world_to_view;
    const glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(view)));
    glUniformMatrix4fv(at("world_to_view"), 1, GL_FALSE, &view[0][0]);
    glUniformMatrix3fv(at("normal_matrix"), 1, GL_FALSE, &normal_matrix[0][0]);
    const glm::vec3 eye = eye_space ? glm::vec3(0.0f) : scene.eye;
    glUniform3fv(at("eye"), 1, &eye[0]);
    glUniform1f(at("ambient"), scene.ambient);
    glUniform1i(at("diffuse_map"), 0);
    const GLsizei count = GLsizei(scene.lights.size());
    std::vector<glm::vec3> positions, colours, attenuations;
    std::vector<float> strengths;
    for (const Light& light : scene.lights) {
      // In eye coordinates as glLightfv puts a light there: x m0 + y m1 + z m2 + m3, in order.
      const glm::vec3 p = light.position;
      positions.push_back(
          eye_space ? glm::vec3(((view[0] * p.x + view[1] * p.y) + view[2] * p.z) + view[3]) : p);
      colours.push_back(light.colour);
      strengths.push_back(light.strength);
      attenuations.push_back(light.attenuation);
    }
    glUniform1i(at("light_count"), count);
    if (count > 0) {
      glUniform3fv(at("light_position"), count, &positions[0][0]);
      glUniform3fv(at("light_colour"), count, &colours[0][0]);
      glUniform1fv(at("light_strength"), count, strengths.data());
      glUniform3fv(at("light_attenuation"), count, &attenuations[0][0]);
    }
    check("setting uniforms");
  }

  void material(const Material& m, bool textured) const {
    glUniform1f(at("shininess"), m.shininess);
    glUniform3fv(at("specular_colour"), 1, &m.specular[0]);
    glUniform1i(at("textured"), textured ? 1 : 0);
    glUniform1i(at("clamped"), m.clamp ? 1 : 0);
  }

 private:
  GLuint id_ = 0;
};

// A texture a path, uploaded bottom row first so that t = v; filtered as the texture rule says,
// repeated or held at the edges as the material says.
class Textures {
 public:
  ~Textures() {
    for (auto& [path, texture] : textures_) glDeleteTextures(1, &texture);
  }

  void bind(const Material& m, TextureLookup lookup) {
    auto [it, added] = textures_.try_emplace(*m.texture, 0);
    if (added) {
      const Picture p = read_picture(*m.texture);
      std::vector<std::uint8_t> bottom_first(p.rgba.size());
      const std::size_t row = std::size_t(p.width) * 4;
      for (int y = 0; y < p.height; ++y)
        std::copy_n(&p.rgba[y * row], row, &bottom_first[(p.height - 1 - y) * row]);
      glGenTextures(1, &it->second);
      glBindTexture(GL_TEXTURE_2D, it->second);
      glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
      glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, p.width, p.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                   bottom_first.data());
    }
    glBindTexture(GL_TEXTURE_2D, it->second);
    const GLint wrap = m.clamp ? GL_CLAMP_TO_EDGE : GL_REPEAT;
    const GLint filter = lookup == TextureLookup::gl_bilinear ? GL_LINEAR : GL_NEAREST;
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
    check("uploading a texture");
  }

 private:
  std::map<std::string, GLuint> textures_;
};

// Colour, id and 24-bit depth renderbuffers in one framebuffer, bound.
class Framebuffer {
 public:
  Framebuffer(int width, int height, GLenum colour_format) {
    glGenFramebuffers(1, &framebuffer_);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    glGenRenderbuffers(3, renderbuffers_);
    const GLenum formats[3] = {colour_format, GL_R32UI, GL_DEPTH_COMPONENT24};
    const GLenum points[3] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_DEPTH_ATTACHMENT};
    for (int i = 0; i < 3; ++i) {
      glBindRenderbuffer(GL_RENDERBUFFER, renderbuffers_[i]);
      glRenderbufferStorage(GL_RENDERBUFFER, formats[i], width, height);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, points[i], GL_RENDERBUFFER, renderbuffers_[i]);
    }
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw Failure("the framebuffer is incomplete: the driver cannot draw this size offscreen");
    const GLenum draw_buffers[2] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
    glDrawBuffers(2, draw_buffers);
    glViewport(0, 0, width, height);
    check("making the framebuffer");
  }
  ~Framebuffer() {
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDeleteRenderbuffers(3, renderbuffers_);
    glDeleteFramebuffers(1, &framebuffer_);
  }
  Framebuffer(const Framebuffer&) = delete;
  Framebuffer& operator=(const Framebuffer&) = delete;

 private:
  GLuint framebuffer_ = 0;
  GLuint renderbuffers_[3] = {};
};

// GL's rows go up from the bottom; the pictures' go down from the top.
template <class T>
void turn_over(std::vector<T>& pixels, std::size_t row, int height) {
  for (int y = 0; y < height / 2; ++y) {
    std::swap_ranges(pixels.begin() + y * row, pixels.begin() + (y + 1) * row,
                     pixels.begin() + (height - 1 - y) * row);
  }
}

class VertexArray {
 public:
  explicit VertexArray(const std::vector<Vertex>& vertices) {
    glGenVertexArrays(1, &array_);
    glBindVertexArray(array_);
    glGenBuffers(1, &buffer_);
    glBindBuffer(GL_ARRAY_BUFFER, buffer_);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(vertices.size() * sizeof(Vertex)), vertices.data(),
                 GL_STATIC_DRAW);
    const struct {
      GLint size;
      std::size_t offset;
    } floats[7] = {{3, offsetof(Vertex, position)},    {3, offsetof(Vertex, normal)},
                   {3, offsetof(Vertex, face_normal)}, {3, offsetof(Vertex, centroid)},
                   {2, offsetof(Vertex, uv)},          {3, offsetof(Vertex, base)},
                   {3, offsetof(Vertex, face_base)}};
    for (GLuint i = 0; i < 7; ++i) {
      glEnableVertexAttribArray(i);
      glVertexAttribPointer(i, floats[i].size, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                            reinterpret_cast<const void*>(floats[i].offset));
    }
    glEnableVertexAttribArray(7);
    glVertexAttribIPointer(7, 1, GL_UNSIGNED_INT, sizeof(Vertex),
                           reinterpret_cast<const void*>(offsetof(Vertex, id)));
    check("the vertex array");
  }
  ~VertexArray() {
    glDeleteBuffers(1, &buffer_);
    glDeleteVertexArrays(1, &array_);
  }
  VertexArray(const VertexArray&) = delete;
  VertexArray& operator=(const VertexArray&) = delete;

 private:
  GLuint array_ = 0, buffer_ = 0;
};

}  // namespace

Drawn draw(const Export& scene, const Geometry& geometry) {
  if (scene.lights.size() > 32) throw Failure("more than 32 lights; this renderer takes 32");
  const bool integer = !scene.lighting.clamp_per_vertex;
  const int w = scene.width, h = scene.height;
  Framebuffer framebuffer(w, h, integer ? GL_RGBA8UI : GL_RGBA8);
  const std::uint8_t* bg = scene.background;
  if (integer) {
    const GLuint clear[4] = {bg[0], bg[1], bg[2], 255};
    glClearBufferuiv(GL_COLOR, 0, clear);
  } else {
    // Each byte over 255 converts back to the same byte in the normalised attachment.
    const GLfloat clear[4] = {bg[0] / 255.0f, bg[1] / 255.0f, bg[2] / 255.0f, 1.0f};
    glClearBufferfv(GL_COLOR, 0, clear);
  }
  const GLuint no_id[4] = {Drawn::no_id, 0, 0, 0};
  glClearBufferuiv(GL_COLOR, 1, no_id);
  const GLfloat farthest = 0.0f;  // the export's depth test is GL_GREATER: 0 is the far end
  glClearBufferfv(GL_DEPTH, 0, &farthest);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_GREATER);
  if (scene.lighting.cull_back) glEnable(GL_CULL_FACE);  // anticlockwise is front
  glPolygonMode(GL_FRONT_AND_BACK, scene.wireframe ? GL_LINE : GL_FILL);
  check("setting up the draw");

  const VertexArray vertices(geometry.vertices);
  const Program lit(defines(scene, false)), unlit(defines(scene, true));
  Textures textures;
  glActiveTexture(GL_TEXTURE0);
  const Program* in_use = nullptr;
  glPointSize(float(scene.point_size));  // GL's square of that side (GL 4.6, 14.4)
  for (const Run& run : geometry.runs) {
    const Program& program = run.kind == RunKind::triangles ? lit : unlit;
    if (in_use != &program) program.use(scene);
    in_use = &program;
    const Material& m = run.material >= 0 ? scene.materials[run.material] : scene.default_material;
    const bool textured = run.kind == RunKind::triangles && m.texture.has_value();
    program.material(m, textured);
    if (textured) textures.bind(m, scene.lighting.texture);
    const GLenum mode = run.kind == RunKind::triangles ? GL_TRIANGLES
                        : run.kind == RunKind::lines   ? GL_LINES
                                                       : GL_POINTS;
    glDrawArrays(mode, run.first_vertex, run.vertex_count);
  }
  check("drawing");

  Drawn out;
  out.colour = {w, h, std::vector<std::uint8_t>(std::size_t(w) * h * 4)};
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, integer ? GL_RGBA_INTEGER : GL_RGBA, GL_UNSIGNED_BYTE,
               out.colour.rgba.data());
  turn_over(out.colour.rgba, std::size_t(w) * 4, h);
  out.ids.resize(std::size_t(w) * h);
  glReadBuffer(GL_COLOR_ATTACHMENT1);
  glReadPixels(0, 0, w, h, GL_RED_INTEGER, GL_UNSIGNED_INT, out.ids.data());
  turn_over(out.ids, std::size_t(w), h);
  check("reading the pictures back");
  return out;
}

}  // namespace gl33
