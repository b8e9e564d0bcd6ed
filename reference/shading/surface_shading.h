// The shading both CPU pipelines share, so that cpu-raster and cpu-ray light a surface the same
// way: what a triangle's corners carry (lit there for flat and Gouraud, notes 5.5), and the
// colour of a point between them (textured, and lit there for Phong, notes 5.6).
#pragma once

#include <array>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "pipeline/rules.h"
#include "scene/scene.h"
#include "shading/lighting.h"

namespace pipediff {

// What travels from the vertices to each pixel, interpolated as the interpolation rule says.
struct Varyings {
  float inverse_depth = 0.0f;  // notes 3.4.1
  glm::vec3 world{0.0f};       // Phong: the point lit
  glm::vec3 normal{0.0f};      // Phong: the normal lit
  glm::vec2 uv{0.0f};
  glm::vec3 base{1.0f};           // Kd times the vertex colour
  glm::vec3 diffuse_light{0.0f};  // flat and Gouraud: lit at the vertices
  glm::vec3 specular_light{0.0f};
  // Perspective-correct interpolation: the attributes above (but depth) travel divided by the
  // vertex's w = f + |z|, with 1/w here; the pixel divides them back. 1 under affine.
  float one_over_w = 1.0f;
};

// f(c...) for each float component of the Varyings given, the same component of each at a time,
// in declaration order: how a rasteriser that interpolates floats sees them.
inline constexpr int varying_components = 19;
template <class F, class... V>
void for_each_component(F&& f, V&... v) {
  f(v.inverse_depth...);
  for (int i = 0; i < 3; ++i) f(v.world[i]...);
  for (int i = 0; i < 3; ++i) f(v.normal[i]...);
  for (int i = 0; i < 2; ++i) f(v.uv[i]...);
  for (int i = 0; i < 3; ++i) f(v.base[i]...);
  for (int i = 0; i < 3; ++i) f(v.diffuse_light[i]...);
  for (int i = 0; i < 3; ++i) f(v.specular_light[i]...);
  f(v.one_over_w...);
}

// Varyings times `k`, all but the depth: the step into and out of perspective-correct form.
Varyings scaled(Varyings v, float k);

// a + t (b - a), every field.
Varyings lerp(const Varyings& a, const Varyings& b, float t);

// A mesh's attributes in world space for one instance.
struct WorldMesh {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;       // the mesh's own `vn`, transformed
  std::vector<glm::vec3> mean_normals;  // notes 5.5, per position, for corners without `vn`
};
WorldMesh to_world(const Mesh& mesh, const glm::mat4& model_to_world, bool need_normals);

// How the points of one triangle get their colour.
struct Surface {
  const Material* material;
  bool lit_per_pixel;  // Phong; otherwise the light was worked out at the vertices (or is 1)
  // colour=round-even: the vertices carry clamp(base * light) and clamp(Ks * specular), as GL
  // clamps each vertex's colour before interpolating it.
  bool clamped_at_vertices = false;
};

struct ShadedTriangle {
  std::array<glm::vec3, 3> positions;  // world space
  std::array<Varyings, 3> corners;     // world, normal, uv, base and the vertices' light
  Surface surface;
};

// The vertex stage's lighting of one triangle: flat (one lighting of the face, at its centroid
// or as GL_FLAT at its last vertex), Gouraud (each vertex), or Phong (normals only, lit later).
ShadedTriangle shade_triangle(const Scene& scene, const LightingModel& lighting,
                              const PipelineRules& rules, Shading shading, const Mesh& mesh,
                              const WorldMesh& world, const Triangle& triangle);

// The material's texture at the point (map_Kd, as the texture rule samples it), 1 without one.
glm::vec3 surface_texel(const Scene& scene, const PipelineRules& rules, const Material& material,
                        const Varyings& v);

// The fragment stage: the colour at one point of a surface, before conversion to 8 bits.
glm::vec3 shade_point(const Scene& scene, const LightingModel& lighting, const PipelineRules& rules,
                      const Surface& surface, const Varyings& v);

}  // namespace pipediff
