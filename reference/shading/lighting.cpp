// notes 5.1 to 5.4: proximity, angle of incidence, specular and ambient lighting.
#include "shading/lighting.h"

#include <cmath>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace pipediff {
namespace {

constexpr float pi = 3.14159265358979f;

// notes 5.1: inverse square, scaled by the light's strength over the sphere's area; or GL's
// 1 / (kc + kl d + kq d^2).
float proximity(const Light& light, float distance, Falloff falloff) {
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
float highlight(float cosine, float n) { return cosine > 0.0f ? std::pow(cosine, n) : 0.0f; }

// The terms of one light: kept in `each_light` when tracing, else in a local that the compiler
// keeps in registers, so that the render's sum stores nothing.
template <bool traced>
TracedLight& terms_of_light(std::vector<TracedLight>* each_light, TracedLight& untraced) {
  if constexpr (traced) {
    return each_light->emplace_back();
  } else {
    return untraced;
  }
}

// light_point, once for the render (traced = false) and once for a pixel's trace.
template <bool traced>
LightTerms sum_lights(const LightingModel& model, glm::vec3 position, glm::vec3 normal,
                      float shininess, std::vector<TracedLight>* each_light) {
  LightTerms terms;
  const glm::vec3 n = glm::normalize(normal);
  const glm::vec3 to_eye = glm::normalize(model.eye - position);
  for (std::size_t i = 0; i < model.lights->size(); ++i) {
    const Light& light = (*model.lights)[i];
    TracedLight untraced;
    TracedLight& term = terms_of_light<traced>(each_light, untraced);
    term.light = int(i);
    const glm::vec3 to_light = light.position - position;
    term.distance = glm::length(to_light);
    if (!(term.distance > 0.0f)) continue;  // a light inside the surface lights nothing
    const glm::vec3 l = to_light / term.distance;
    term.visibility = model.visibility ? (*model.visibility)(position, n, i) : 1.0f;
    if (term.visibility == 0.0f) continue;  // in shadow
    term.falloff = term.visibility * proximity(light, term.distance, model.falloff);
    const float n_dot_l = glm::dot(n, l);

    // notes 5.2: angle of incidence; none through the surface.
    term.incidence = std::max(0.0f, n_dot_l);
    term.diffuse = light.colour * (term.falloff * term.incidence);
    terms.diffuse += term.diffuse;

    if (model.specular == Specular::reflected_ray) {
      // notes 5.3: the incident ray runs from the light to the surface.
      const glm::vec3 r = reflect_ray(-l, n);
      term.specular_factor = highlight(glm::dot(r, to_eye), shininess);
    } else if (n_dot_l > 0.0f) {
      const glm::vec3 h = glm::normalize(l + to_eye);
      term.specular_factor = highlight(glm::dot(n, h), shininess);
    }
    term.specular = light.colour * (term.falloff * term.specular_factor);
    terms.specular += term.specular;
  }

  // notes 5.4: ambient light as a floor under the diffuse light, or added to it.
  if (model.ambient_rule == Ambient::floor) {
    terms.diffuse = glm::max(terms.diffuse, glm::vec3(model.ambient));
  } else {
    terms.diffuse += glm::vec3(model.ambient);
  }
  return terms;
}

}  // namespace

glm::vec3 reflect_ray(glm::vec3 incident, glm::vec3 normal) {
  return incident - 2.0f * glm::dot(incident, normal) * normal;
}

LightTerms light_point(const LightingModel& model, glm::vec3 position, glm::vec3 normal,
                       float shininess) {
  return sum_lights<false>(model, position, normal, shininess, nullptr);
}

LightTerms light_point(const LightingModel& model, glm::vec3 position, glm::vec3 normal,
                       float shininess, std::vector<TracedLight>& each_light) {
  return sum_lights<true>(model, position, normal, shininess, &each_light);
}

}  // namespace pipediff
