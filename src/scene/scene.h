// Scene: plain data shared by every pipeline (notes 1.1). Meshes, materials, textures and
// lights are referenced by integer index; -1 means "none". World space is right-handed with
// +y up; a camera looks down its own -z (notes 3.4.1: +z points into the camera).
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "base/named_values.h"
#include "image/image.h"

namespace pipediff {

// One corner of a triangle: indices into its mesh's attribute arrays (as an OBJ face gives them).
struct Corner {
  int position = -1;
  int uv = -1;      // -1: the face gave no texture coordinate
  int normal = -1;  // -1: the face gave no normal
};

struct Triangle {
  std::array<Corner, 3> corners;
  int material = -1;  // index into Scene::materials; -1: the default material
};

struct Mesh {
  std::string name;  // the file it came from, or a generated name
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> colours;   // per position when the OBJ gave `v x y z r g b`, else empty
  std::vector<glm::vec2> uvs;       // OBJ `vt`: v points up, (0, 0) is the image's bottom left
  std::vector<glm::vec3> normals;   // OBJ `vn`, as given (normalised when loaded)
  std::vector<Triangle> triangles;  // polygons are triangulated as fans when loaded
  std::vector<std::array<int, 2>> lines;  // OBJ `l` polylines, split into segments
  std::vector<int> points;                // OBJ `p`
};

// The subset of an MTL material that the notes' lighting uses (notes 5).
struct Material {
  std::string name;
  glm::vec3 diffuse{0.8f};     // Kd
  glm::vec3 specular{0.0f};    // Ks
  float shininess = 32.0f;     // Ns: the specular exponent of notes 5.3
  int diffuse_texture = -1;    // map_Kd: index into Scene::textures
  bool clamp_texture = false;  // map_Kd -clamp on: coordinates held to [0, 1], not repeated
};

struct Texture {
  std::string path;
  Image image;
};

// An object placed in the world (notes 1.1.1): model to world as one matrix.
struct Instance {
  int mesh = -1;
  glm::mat4 model_to_world{1.0f};
};

// A point light; its intensity falls off with distance: S / (4 pi d^2) under the notes (5.1),
// 1 / (kc + kl d + kq d^2) under GL's rule. Scene files that give no attenuation get
// gl_attenuation_for(strength): the same inverse square far away, but finite at the light.
struct Light {
  glm::vec3 position{0.0f};
  glm::vec3 colour{1.0f};
  float strength = 1.0f;
  glm::vec3 attenuation{1.0f, 0.0f, 0.0f};  // kc, kl, kq
};

// kc = 1, kl = 0, kq = 4 pi / S.
inline glm::vec3 gl_attenuation_for(float strength) {
  constexpr float four_pi = 4.0f * 3.14159265358979f;
  return {1.0f, 0.0f, strength > 0.0f ? four_pi / strength : 0.0f};
}

// notes 2.2: position and orientation C = [r u f] (columns: right, up, forward where forward
// points from the scene into the camera). notes 3.4: the image plane; see camera.h.
struct Camera {
  glm::vec3 position{0.0f, 0.0f, 4.0f};
  glm::mat3 orientation{1.0f};
  float focal_length = 2.0f;  // distance f of notes 3.4, in world units
  float plane_height = 1.5f;  // world units of the image plane that span the image's height
};

enum class Shading { flat, gouraud, phong };
// Each shading by the one name every option, scene key, manifest key, window control and report
// uses, in the enum's order.
inline constexpr std::array<std::string_view, 3> shading_names{"flat", "gouraud", "phong"};
inline const char* shading_name(Shading shading) {
  return shading_names[std::size_t(shading)].data();  // the literals end in a null
}
// The shading `name` names; false when it names none.
inline bool shading_named(std::string_view name, Shading& shading) {
  return value_named(shading_names, name, shading);
}
// What a message says of a name that is none: "unknown shading 'x'; use flat, gouraud or phong".
inline std::string unknown_shading(std::string_view name) {
  return "unknown shading " + not_one_of(shading_names, name);
}

inline constexpr int max_point_size = 64;  // pixels; GlScene also checks the context's range

struct RenderSettings {
  Shading shading = Shading::phong;
  int width = 512;
  int height = 512;
  bool wireframe = false;  // stroke triangle edges (notes 3.2) instead of filling them
  float ambient = 0.1f;    // notes 5.4: the ambient level, applied as the ambient rule says
  glm::vec3 background{0.0f};
  int point_size = 0;  // pixels across an OBJ point; 0: fitted to the image (render_request.h)
};

struct Scene {
  std::vector<Mesh> meshes;
  std::vector<Material> materials;
  std::vector<Texture> textures;
  std::vector<Instance> instances;
  std::vector<Light> lights;
  Camera camera;
  RenderSettings settings;
};

// Material used by triangles with material -1 (an OBJ without usemtl).
inline const Material& default_material() {
  static const Material material{"default"};
  return material;
}

// A triangle's material: scene.materials[index], or the default for -1.
inline const Material& material_of(const Scene& scene, int index) {
  return index >= 0 ? scene.materials[index] : default_material();
}

// The colour of a position (OBJ `v x y z r g b`), white when the mesh gives none.
inline glm::vec3 vertex_colour(const Mesh& mesh, int position) {
  return mesh.colours.empty() ? glm::vec3(1.0f) : mesh.colours[position];
}

// A corner's base colour: the material's Kd times the vertex colour.
inline glm::vec3 corner_base(const Material& material, const Mesh& mesh, const Corner& corner) {
  return material.diffuse * vertex_colour(mesh, corner.position);
}

// Flat shading gives a face one colour as well as one lighting: at its centroid (the notes'
// flat rule) the mean of its corners' base colours, computed here for every pipeline alike.
inline glm::vec3 face_mean_base(const Material& material, const Mesh& mesh,
                                const Triangle& triangle) {
  return (corner_base(material, mesh, triangle.corners[0]) +
          corner_base(material, mesh, triangle.corners[1]) +
          corner_base(material, mesh, triangle.corners[2])) /
         3.0f;
}

}  // namespace pipediff
