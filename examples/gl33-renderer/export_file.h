// What a pipediff export says (pipediff's docs/pipelines.md, "Drawing the same picture
// elsewhere"), read into plain data: the picture, the rules that matter to a GL renderer, the
// camera's matrices, the lights, the materials and the models.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace gl33 {

enum class Shading { flat, gouraud, phong };
enum class TextureLookup { notes_nearest, gl_nearest, gl_bilinear };

struct Light {
  glm::vec3 position{0.0f};
  glm::vec3 colour{1.0f};
  float strength = 1.0f;
  glm::vec3 attenuation{1.0f, 0.0f, 0.0f};  // kc, kl, kq
};

struct Material {
  std::string name;
  glm::vec3 diffuse{0.8f};
  glm::vec3 specular{0.0f};
  float shininess = 32.0f;
  std::optional<std::string> texture;  // an absolute path
  bool clamp = false;
};

// The export's choices of the lighting equation and of the steps around it.
struct Lighting {
  bool half_vector = true;  // else the reflected ray
  bool attenuation = true;  // 1 / (kc + kl d + kq d^2), else S / (4 pi d^2)
  bool ambient_added = true;
  bool flat_at_vertex = true;    // the provoking (last) vertex, else the centroid
  bool clamp_per_vertex = true;  // and round to bytes, else clamp per pixel and truncate
  bool perspective = true;       // else affine interpolation
  bool eye_space = true;         // lit in GL's eye coordinates (world_to_view), else world space
  bool cull_back = false;        // the faces rule
  bool cull_near = false;        // the near rule: drop a triangle with a corner behind the eye
  TextureLookup texture = TextureLookup::gl_nearest;
};

// One placed model: an OBJ file, its transform, and where its primitives' ids start.
struct Model {
  std::optional<std::string> file;  // null: pipediff made it in memory
  std::string name;
  glm::mat4 model_to_world{1.0f};
  std::size_t vertices = 0;
  std::map<std::string, int> materials;  // usemtl name -> index into Export::materials
  std::uint32_t first_triangle = 0, triangle_count = 0;
  std::uint32_t first_line = 0, line_count = 0;
  std::uint32_t first_point = 0, point_count = 0;
  bool every_vertex_a_point = false;
};

struct Export {
  int width = 0, height = 0;
  std::uint8_t background[4] = {0, 0, 0, 255};
  Shading shading = Shading::phong;
  bool wireframe = false;
  int point_size = 1;  // glPointSize for the OBJ points
  std::string rules;   // the spec, for messages
  // The rules at a value GL does not draw (coverage=rakes, ...): GL draws them its own way.
  std::vector<std::string> drawn_as_gl;
  glm::vec3 eye{0.0f};
  glm::vec3 forward{0.0f, 0.0f, 1.0f};  // the camera's f: from the scene into the camera
  glm::mat4 world_to_view{1.0f};        // GL_MODELVIEW: world to eye coordinates
  glm::mat4 world_to_clip{1.0f};
  float ambient = 0.0f;
  std::vector<Light> lights;
  Lighting lighting;
  std::vector<Material> materials;
  Material default_material;
  std::vector<Model> models;
  std::uint64_t primitive_count = 0;
};

// Throws Failure naming the file and the key that is missing or of the wrong kind.
Export read_export(const std::string& path);

}  // namespace gl33
