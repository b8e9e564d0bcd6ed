// The shading both CPU pipelines share, so that cpu-raster and cpu-ray light a surface the same
// way: what a triangle's corners carry (lit there for flat and Gouraud, notes 5.5), and the
// colour of a point between them (textured, and lit there for Phong, notes 5.6).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "base/always_inline.h"
#include "pipeline/eye_space.h"
#include "pipeline/rules.h"
#include "scene/scene.h"
#include "shading/lerp.h"
#include "shading/lighting.h"
#include "shading/texture_sampling.h"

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

// The Varyings whose components, in for_each_component's order, are the first of `c`.
template <std::size_t N>
PIPEDIFF_ALWAYS_INLINE Varyings varyings_of(const std::array<float, N>& c) {
  static_assert(N >= varying_components);
  return {c[0],
          {c[1], c[2], c[3]},
          {c[4], c[5], c[6]},
          {c[7], c[8]},
          {c[9], c[10], c[11]},
          {c[12], c[13], c[14]},
          {c[15], c[16], c[17]},
          c[18]};
}

// Varyings times `k`, all but the depth: the step into and out of perspective-correct form (in
// place, or a scaled copy).
// Inline, as lerp below and shade_point: the fragment stage runs them at every pixel.
PIPEDIFF_ALWAYS_INLINE void scale(Varyings& v, float k) {
  v.world *= k;
  v.normal *= k;
  v.uv *= k;
  v.base *= k;
  v.diffuse_light *= k;
  v.specular_light *= k;
  v.one_over_w *= k;
}
PIPEDIFF_ALWAYS_INLINE Varyings scaled(Varyings v, float k) {
  scale(v, k);
  return v;
}

// a + t (b - a), every field.
PIPEDIFF_ALWAYS_INLINE Varyings lerp(const Varyings& a, const Varyings& b, float t) {
  Varyings r;
  r.inverse_depth = pipediff::lerp(a.inverse_depth, b.inverse_depth, t);
  r.world = pipediff::lerp(a.world, b.world, t);
  r.normal = pipediff::lerp(a.normal, b.normal, t);
  r.uv = pipediff::lerp(a.uv, b.uv, t);
  r.base = pipediff::lerp(a.base, b.base, t);
  r.diffuse_light = pipediff::lerp(a.diffuse_light, b.diffuse_light, t);
  r.specular_light = pipediff::lerp(a.specular_light, b.specular_light, t);
  r.one_over_w = pipediff::lerp(a.one_over_w, b.one_over_w, t);
  return r;
}

// A mesh's attributes in world space for one instance.
struct WorldMesh {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;       // the mesh's own `vn`, transformed
  std::vector<glm::vec3> mean_normals;  // notes 5.5, per position, for corners without `vn`
  // The material every triangle has, where they all have one (-1 is the default material).
  std::optional<int> one_material;
};
WorldMesh to_world(const Mesh& mesh, const glm::mat4& model_to_world, bool need_normals);

// How the points of one triangle get their colour.
struct Surface {
  const Material* material;
  bool lit_per_pixel;  // Phong; otherwise the light was worked out at the vertices (or is 1)
  // colour=round-even: the vertices carry clamp(base * light) and clamp(Ks * specular), as GL
  // clamps each vertex's colour before interpolating it.
  bool clamped_at_vertices = false;
  // Flat shading: the base colour and the light are the face's, the same at every corner, and
  // every fragment takes them as they are (face_values), as GL copies the provoking vertex's.
  bool flat = false;
};

struct ShadedTriangle {
  std::array<glm::vec3, 3> positions;  // world space
  std::array<Varyings, 3> corners;     // world, normal, uv, base and the vertices' light
  Surface surface;
};

// notes 5.5's flat shading gives a face one colour; GL_FLAT copies the provoking vertex's values
// to every fragment (llvmpipe sets them up as constant planes). Interpolated instead, with the
// perspective divide, they land a float step either side of the value: a step of 255 wherever
// the colour sits on a rounding tie (an ambient of 0.1 is 25.5). These are the values a flat
// surface takes from a corner, never interpolated nor divided by w.
PIPEDIFF_ALWAYS_INLINE void take_face_values(Varyings& v, const Varyings& face) {
  v.base = face.base;
  v.diffuse_light = face.diffuse_light;
  v.specular_light = face.specular_light;
}

// Into perspective-correct form (notes 3.3.1): the attributes times the vertex's 1/w, but a flat
// surface's face values, which travel as they are.
PIPEDIFF_ALWAYS_INLINE void to_perspective_form(Varyings& v, float one_over_w,
                                                const Surface& surface) {
  if (!surface.flat) return scale(v, one_over_w);
  const Varyings face = v;
  scale(v, one_over_w);
  take_face_values(v, face);
}

// The vertex stage's lighting of one triangle: flat (one lighting of the face, at its centroid
// or as GL_FLAT at its last vertex), Gouraud (each vertex), or Phong (normals only, lit later).
// Lit in world space, or in GL's eye coordinates where `eye` is given (`lighting`'s lights and
// eye then there too, pipeline/eye_space.h); the corners' world and normal are those of the space
// it is lit in. `lit_positions`: light_positions under the same lighting and space, or null;
// Gouraud then takes a corner's light from there where the corner has the position's mean normal.
ShadedTriangle shade_triangle(const Scene& scene, const LightingModel& lighting,
                              const PipelineRules& rules, Shading shading, const Mesh& mesh,
                              const WorldMesh& world, const Triangle& triangle,
                              const LightTerms* lit_positions = nullptr,
                              const EyeSpace* eye = nullptr);

// notes 5.5: Gouraud's light at positions [first, last) of a mesh of one material (one_material),
// each lit with its mean normal: what shade_triangle gives every corner with that normal (its
// light, or its clamped colours under colour=round-even), bit for bit, worked out once per
// position instead of at each of the (about six) corners that share it; in eye coordinates where
// `eye` is given.
void light_positions(const Scene& scene, const LightingModel& lighting, const PipelineRules& rules,
                     const Mesh& mesh, const WorldMesh& world, std::size_t first, std::size_t last,
                     LightTerms* lit, const EyeSpace* eye = nullptr);

// The material's map_Kd at the point, as the texture rule samples it.
PIPEDIFF_ALWAYS_INLINE glm::vec3 texture_texel(const Scene& scene, const PipelineRules& rules,
                                               const Material& material, const Varyings& v) {
  // GL looks a texture up projectively, at (s, t) / q with q = 1 interpolated as every varying
  // is: after the perspective divide, q is 1 or an ulp from it (one_over_w times w). llvmpipe
  // divides as a multiplication by 1 / q (its projective lookup, fixed function and GLSL's
  // textureProj alike); s / q itself picks the next texel where s q lands on a texel edge.
  const glm::vec2 st =
      rules.texture == TextureFilter::notes_nearest ? v.uv : v.uv * (1.0f / v.one_over_w);
  return sample_texture(scene.textures[material.diffuse_texture].image, st, rules.texture,
                        material.clamp_texture ? TextureWrap::clamp_to_edge : TextureWrap::repeat);
}

// The material's texture at the point (texture_texel), 1 without one.
PIPEDIFF_ALWAYS_INLINE glm::vec3 surface_texel(const Scene& scene, const PipelineRules& rules,
                                               const Material& material, const Varyings& v) {
  return material.diffuse_texture < 0 ? glm::vec3(1.0f) : texture_texel(scene, rules, material, v);
}

// The components of Varyings (bit k: the k-th float for_each_component visits) that shade_point
// reads for the surface, with the depth and 1/w: all a rasteriser must interpolate at a pixel.
std::uint32_t shaded_components(const Surface& surface);
inline constexpr std::uint32_t all_components = (1u << varying_components) - 1;

// The fragment stage: the colour at one point of a surface, before conversion to 8 bits.
PIPEDIFF_ALWAYS_INLINE glm::vec3 shade_point(const Scene& scene, const LightingModel& lighting,
                                             const PipelineRules& rules, const Surface& surface,
                                             const Varyings& v) {
  const Material& material = *surface.material;
  const glm::vec3 texel = surface_texel(scene, rules, material, v);
  if (surface.lit_per_pixel) {
    // notes 5.6: light each pixel with the interpolated normal.
    const LightTerms light = light_point(lighting, v.world, v.normal, material.shininess);
    return surface_colour(light, v.base * texel, material.specular);
  }
  if (surface.clamped_at_vertices) {
    // GL: the vertices' lit colours, clamped there, modulate the texel (specular added after).
    return texel * v.diffuse_light + v.specular_light;
  }
  return surface_colour({v.diffuse_light, v.specular_light}, v.base * texel, material.specular);
}

// shade_point at `count` points of one surface (1 to Lanes::count), colours[k] shade_point's at
// points[k] bit for bit: Phong's lighting runs over Lanes (light_points), eight pixels at once as
// llvmpipe's shader runs them. A rasteriser's: no shadows.
void shade_points(const Scene& scene, const LightingModel& lighting, const PipelineRules& rules,
                  const Surface& surface, const Varyings* points, int count, glm::vec3* colours);

}  // namespace pipediff
