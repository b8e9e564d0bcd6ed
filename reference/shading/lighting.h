// The lighting equation of notes 5, written once for the CPU pipelines (its GLSL twin lives in
// gl/shaders/lighting.glsl). For each point light, with L the unit vector to the light, d its
// distance, N the unit normal and V the unit vector to the camera:
//   proximity  P = S / (4 pi d^2)                       (5.1, falloff=inverse-square)
//          or  P = 1 / (kc + kl d + kq d^2)             (falloff=gl)
//   incidence  D = max(0, N.L)                          (5.2)
//   specular   R = I - 2 (I.N) N with I = -L,  max(0, R.V)^n   (5.3, specular=reflected)
//          or  H = normalize(L + V),  max(0, N.H)^n, only where N.L > 0  (specular=half-vector)
// summed over the lights into a diffuse light and a specular light, then ambient (5.4): the
// diffuse light is raised to at least a (ambient=floor) or has a added (ambient=add).
// The colour is base * diffuse light + Ks * specular light, with base = Kd (times a texel);
// fixed-function GL's vertex colours are the same sum in its own order (gl_vertex_colours).
#pragma once

#include <cstddef>
#include <vector>

#include <glm/vec3.hpp>

#include "pipeline/pixel_trace.h"
#include "pipeline/rules.h"
#include "scene/scene.h"
#include "shading/lanes.h"

namespace pipediff {

// Shadows (cpu-ray): how much of light `light` reaches `point`, from 0 to 1. Ambient light is
// never shadowed. Rasterisers leave it out: every light reaches every point.
class LightVisibility {
 public:
  virtual ~LightVisibility() = default;
  virtual float operator()(glm::vec3 point, glm::vec3 normal, std::size_t light) const = 0;
};

struct LightingModel {
  const std::vector<Light>* lights = nullptr;
  glm::vec3 eye{0.0f};  // the camera position: V points from the surface to it
  float ambient = 0.0f;
  Specular specular = Specular::reflected_ray;
  Falloff falloff = Falloff::inverse_square;
  Ambient ambient_rule = Ambient::floor;
  const LightVisibility* visibility = nullptr;
};

// The scene's lights in world space, seen from its camera, lit as the `specular`, `falloff` and
// `ambient` rules say.
LightingModel world_lighting(const Scene& scene, const PipelineRules& rules);

// The light arriving at a point (or at eight, over LaneVec3), before it meets the material's
// colours.
template <class Vec3>
struct BasicLightTerms {
  Vec3 diffuse{0.0f};   // multiplies the base colour (Kd, texel, vertex colour)
  Vec3 specular{0.0f};  // multiplies Ks
};
using LightTerms = BasicLightTerms<glm::vec3>;
using LaneLightTerms = BasicLightTerms<LaneVec3>;

// `normal` need not be unit length; it is normalised here.
LightTerms light_point(const LightingModel& model, glm::vec3 position, glm::vec3 normal,
                       float shininess);

// The same, bit for bit, also appending each light's terms to `each_light` in the scene's order
// (a pixel's trace). An overload, not a defaulted pointer, so that the render's light_point does
// not even test for one.
LightTerms light_point(const LightingModel& model, glm::vec3 position, glm::vec3 normal,
                       float shininess, std::vector<TracedLight>& each_light);

// light_point at eight points at once, each lane's terms light_point's bit for bit: the same
// equation over Lanes, for a rasteriser's run of pixels. Without shadows (model.visibility null).
LaneLightTerms light_points(const LightingModel& model, const LaneVec3& positions,
                            const LaneVec3& normals, float shininess);

// Fixed-function GL's colours of a lit vertex with the ambient added (GL 2.1, 2.14.1): the
// primary colour base a plus, light by light, (P D) (L base), the secondary the sum of
// (P S) (L Ks), added up in that order as Mesa's vertex program adds them (the scene's colour
// first). light_point's terms times base and Ks, in another order of roundings: a step of 255
// apart where a colour sits on a tie (Kd 0.8 under an ambient of 0.125 is exactly 0.1).
struct VertexColours {
  glm::vec3 primary{0.0f};    // diffuse and ambient: what a texel modulates
  glm::vec3 secondary{0.0f};  // specular, added after texturing
};
VertexColours gl_vertex_colours(const LightingModel& model, glm::vec3 position, glm::vec3 normal,
                                float shininess, glm::vec3 base, glm::vec3 specular);

// notes 5.3: the reflection of the incident ray i about the unit normal n (a glm::vec3, or
// eight as a LaneVec3).
template <class Vec3>
Vec3 reflect_ray(const Vec3& incident, const Vec3& normal) {
  return incident - 2.0f * dot(incident, normal) * normal;
}

inline glm::vec3 surface_colour(const LightTerms& light, glm::vec3 base, glm::vec3 specular) {
  return base * light.diffuse + specular * light.specular;
}

}  // namespace pipediff
