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

}  // namespace

glm::vec3 reflect_ray(glm::vec3 incident, glm::vec3 normal) {
  return incident - 2.0f * glm::dot(incident, normal) * normal;
}

LightTerms light_point(const LightingModel& model, glm::vec3 position, glm::vec3 normal,
                       float shininess) {
  LightTerms terms;
  const glm::vec3 n = glm::normalize(normal);
  const glm::vec3 to_eye = glm::normalize(model.eye - position);
  for (std::size_t i = 0; i < model.lights->size(); ++i) {
    const Light& light = (*model.lights)[i];
    const glm::vec3 to_light = light.position - position;
    const float distance = glm::length(to_light);
    if (!(distance > 0.0f)) continue;  // a light inside the surface lights nothing
    const glm::vec3 l = to_light / distance;
    const float visible = model.visibility ? (*model.visibility)(position, n, i) : 1.0f;
    if (visible == 0.0f) continue;  // in shadow
    const float falloff = visible * proximity(light, distance, model.falloff);
    const float n_dot_l = glm::dot(n, l);

    // notes 5.2: angle of incidence; none through the surface.
    terms.diffuse += light.colour * (falloff * std::max(0.0f, n_dot_l));

    float shine = 0.0f;
    if (model.specular == Specular::reflected_ray) {
      // notes 5.3: the incident ray runs from the light to the surface.
      const glm::vec3 r = reflect_ray(-l, n);
      shine = highlight(glm::dot(r, to_eye), shininess);
    } else if (n_dot_l > 0.0f) {
      const glm::vec3 h = glm::normalize(l + to_eye);
      shine = highlight(glm::dot(n, h), shininess);
    }
    terms.specular += light.colour * (falloff * shine);
  }

  // notes 5.4: ambient light as a floor under the diffuse light, or added to it.
  if (model.ambient_rule == Ambient::floor) {
    terms.diffuse = glm::max(terms.diffuse, glm::vec3(model.ambient));
  } else {
    terms.diffuse += glm::vec3(model.ambient);
  }
  return terms;
}

}  // namespace pipediff
