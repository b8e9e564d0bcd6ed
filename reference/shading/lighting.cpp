// notes 5.1 to 5.4: proximity, angle of incidence, specular and ambient lighting.
#include "shading/lighting.h"

#include <cmath>
#include <type_traits>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "base/always_inline.h"

namespace pipediff {
namespace {

constexpr float pi = 3.14159265358979f;

// The equation is written once, over a Real that is float (one point) or Lanes (eight points,
// lanes.h): where a float returns early, Lanes compute every lane and keep the lanes that go on.
template <class Real>
constexpr bool is_lanes = std::is_same_v<Real, Lanes>;

// notes 5.1: inverse square, scaled by the light's strength over the sphere's area; or GL's
// 1 / (kc + kl d + kq d^2).
template <class Real>
PIPEDIFF_ALWAYS_INLINE Real proximity(const Light& light, const Real& distance, Falloff falloff) {
  if (falloff == Falloff::gl_attenuation) {
    const glm::vec3 k = light.attenuation;
    return 1.0f / (k.x + k.y * distance + k.z * distance * distance);
  }
  return light.strength / (4.0f * pi * distance * distance);
}

// notes 5.3: the highlight, cos^n of the angle, and none where the cosine is not positive. That
// is max(0, cos)^n for every n > 0; it also decides n = 0 (an MTL's `Ns 0`), where max(0, cos)^0
// would light the far side of the highlight as fully as its centre and GLSL leaves pow(0, 0)
// undefined.
template <class Real>
PIPEDIFF_ALWAYS_INLINE Real highlight(const Real& cosine, float n) {
  return power_where_positive(cosine, n);
}

// What one light gives a point: a pixel's trace shows every field (TracedLight).
template <class Real>
struct OneLightTerms {
  Real distance{0.0f};
  Real visibility{1.0f};
  Real falloff{0.0f};
  Real incidence{0.0f};
  Real specular_factor{0.0f};
  Vec3Of<Real> diffuse{0.0f};
  Vec3Of<Real> specular{0.0f};
};

// Light `i` at the point, whose unit normal is n and unit vector to the eye to_eye.
template <class Real>
PIPEDIFF_ALWAYS_INLINE OneLightTerms<Real> light_one(const LightingModel& model, std::size_t i,
                                                     const Vec3Of<Real>& position,
                                                     const Vec3Of<Real>& n,
                                                     const Vec3Of<Real>& to_eye, float shininess) {
  using Vec3 = Vec3Of<Real>;
  const Light& light = (*model.lights)[i];
  OneLightTerms<Real> term;
  const Vec3 to_light = Vec3(light.position) - position;
  term.distance = length(to_light);
  const auto reaches = term.distance > Real(0.0f);  // a light inside the surface lights nothing
  if (!any(reaches)) return term;
  const Vec3 l = to_light / term.distance;
  if constexpr (!is_lanes<Real>) {  // shadows are cpu-ray's, a point at a time
    term.visibility = model.visibility ? (*model.visibility)(position, n, i) : 1.0f;
    if (term.visibility == 0.0f) return term;  // in shadow
  }
  term.falloff = term.visibility * proximity(light, term.distance, model.falloff);
  const Real n_dot_l = dot(n, l);

  // notes 5.2: angle of incidence; none through the surface.
  term.incidence = max_of(Real(0.0f), n_dot_l);
  term.diffuse = Vec3(light.colour) * (term.falloff * term.incidence);

  if (model.specular == Specular::reflected_ray) {
    // notes 5.3: the incident ray runs from the light to the surface.
    const Vec3 r = reflect_ray(-l, n);
    term.specular_factor = highlight(dot(r, to_eye), shininess);
  } else if (const auto toward_light = n_dot_l > Real(0.0f); any(toward_light)) {
    const Vec3 h = normalize(l + to_eye);
    term.specular_factor = select(toward_light, highlight(dot(n, h), shininess), Real(0.0f));
  }
  term.specular = Vec3(light.colour) * (term.falloff * term.specular_factor);
  if constexpr (is_lanes<Real>) {
    // The lanes it does not reach get none of it, as a float returns early.
    term.diffuse = select(reaches, term.diffuse, Vec3(0.0f));
    term.specular = select(reaches, term.specular, Vec3(0.0f));
  }
  return term;
}

// light_point, once for the render (traced = false) and once for a pixel's trace; over Lanes,
// light_points.
template <class Real, bool traced>
PIPEDIFF_ALWAYS_INLINE BasicLightTerms<Vec3Of<Real>> sum_lights(
    const LightingModel& model, const Vec3Of<Real>& position, const Vec3Of<Real>& normal,
    float shininess, std::vector<TracedLight>* each_light) {
  using Vec3 = Vec3Of<Real>;
  BasicLightTerms<Vec3> terms;
  const Vec3 n = normalize(normal);
  const Vec3 to_eye = normalize(Vec3(model.eye) - position);
  for (std::size_t i = 0; i < model.lights->size(); ++i) {
    const OneLightTerms<Real> term = light_one<Real>(model, i, position, n, to_eye, shininess);
    if constexpr (traced) {
      each_light->push_back({int(i), term.distance, term.visibility, term.falloff, term.incidence,
                             term.specular_factor, term.diffuse, term.specular});
    }
    terms.diffuse += term.diffuse;
    terms.specular += term.specular;
  }

  // notes 5.4: ambient light as a floor under the diffuse light, or added to it.
  if (model.ambient_rule == Ambient::floor) {
    terms.diffuse = max_of(terms.diffuse, Vec3(model.ambient));
  } else {
    terms.diffuse += Vec3(model.ambient);
  }
  return terms;
}

}  // namespace

VertexColours gl_vertex_colours(const LightingModel& model, glm::vec3 position, glm::vec3 normal,
                                float shininess, glm::vec3 base, glm::vec3 specular) {
  VertexColours colours;
  colours.primary = base * model.ambient;  // the scene's colour: a times the material's ambient
  const glm::vec3 n = glm::normalize(normal);
  const glm::vec3 to_eye = glm::normalize(model.eye - position);
  for (std::size_t i = 0; i < model.lights->size(); ++i) {
    const OneLightTerms<float> term = light_one<float>(model, i, position, n, to_eye, shininess);
    const glm::vec3 colour = (*model.lights)[i].colour;
    colours.primary += (term.falloff * term.incidence) * (colour * base);
    colours.secondary += (term.falloff * term.specular_factor) * (colour * specular);
  }
  return colours;
}

LightingModel world_lighting(const Scene& scene, const PipelineRules& rules) {
  LightingModel model;
  model.lights = &scene.lights;
  model.eye = scene.camera.position;
  model.ambient = scene.settings.ambient;
  model.specular = rules.specular;
  model.falloff = rules.falloff;
  model.ambient_rule = rules.ambient;
  return model;
}

LightTerms light_point(const LightingModel& model, glm::vec3 position, glm::vec3 normal,
                       float shininess) {
  return sum_lights<float, false>(model, position, normal, shininess, nullptr);
}

LightTerms light_point(const LightingModel& model, glm::vec3 position, glm::vec3 normal,
                       float shininess, std::vector<TracedLight>& each_light) {
  return sum_lights<float, true>(model, position, normal, shininess, &each_light);
}

LaneLightTerms light_points(const LightingModel& model, const LaneVec3& positions,
                            const LaneVec3& normals, float shininess) {
  return sum_lights<Lanes, false>(model, positions, normals, shininess, nullptr);
}

}  // namespace pipediff
