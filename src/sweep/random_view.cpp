// Drawing a random view (random_view.h).
#include "sweep/random_view.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "scene/camera.h"
#include "sweep/random.h"

namespace pipediff {
namespace {

constexpr double pi = 3.14159265358979323846;
constexpr double degrees = pi / 180.0;

glm::vec3 on_sphere(SweepRandom& random) {
  // Uniform on the unit sphere: z uniform in [-1, 1], the angle about it uniform.
  const double z = random.uniform(-1.0, 1.0), a = random.uniform(0.0, 2.0 * pi);
  const double s = std::sqrt(std::max(0.0, 1.0 - z * z));
  return {float(s * std::cos(a)), float(s * std::sin(a)), float(z)};
}

// A light colour as users write one: white, tenths from 0.4, or bytes from 102 (0.4 x 255).
glm::vec3 round_colour(SweepRandom& random) {
  const int kind = random.integer(0, 2);
  if (kind == 0) return glm::vec3(1.0f);
  auto channel = [&] {
    return kind == 1 ? float(random.integer(4, 10)) / 10.0f
                     : float(random.integer(102, 255)) / 255.0f;
  };
  const float r = channel(), g = channel(), b = channel();
  return {r, g, b};
}

// The angle between two directions, in radians.
double angle_between(glm::vec3 a, glm::vec3 b) {
  const double c = glm::dot(glm::normalize(a), glm::normalize(b));
  return std::acos(std::clamp(c, -1.0, 1.0));
}

}  // namespace

SweepCase random_case(std::uint64_t seed, int index, const CaseLimits& limits) {
  SweepRandom random(seed, std::uint64_t(index));
  SweepCase c;
  c.index = index;
  const glm::vec3 centre = limits.frame.empty ? glm::vec3(0.0f) : limits.frame.centre();
  const double radius = std::max(
      limits.frame.empty ? 1.0 : 0.5 * double(glm::length(limits.frame.max - limits.frame.min)),
      1e-6);

  const bool fixed_function = random.chance(0.5);  // drawn always: the rest of the case stays
  c.pipeline = limits.gl_fixed && fixed_function ? "gl-fixed" : "gl-shader";
  c.shading = Shading(random.integer(0, c.pipeline == "gl-fixed" ? 1 : 2));
  c.faces = random.chance(0.5) ? Faces::cull_back : Faces::all;
  c.width = random.integer(160, 480);
  c.height = random.integer(160, 480);

  // The camera (notes 2.2): on a sphere about the centre, looking at a jittered target.
  const double azimuth = random.uniform(0.0, 2.0 * pi);
  const double elevation = random.uniform(-60.0, 60.0) * degrees;
  const double distance = radius * random.uniform(1.6, 4.0);
  const glm::vec3 direction{float(std::cos(elevation) * std::sin(azimuth)),
                            float(std::sin(elevation)),
                            float(std::cos(elevation) * std::cos(azimuth))};
  c.position = centre + direction * float(distance);
  c.look_at = centre + on_sphere(random) * float(0.25 * radius * random.uniform(0.0, 1.0));

  // notes 3.4: the centre of projection sits focal_length behind the position. The bounding
  // sphere, seen from there, lies within `needed` of the view axis; the smaller of the two
  // half-angles of the picture gets 2% to 50% more than that.
  c.focal_length = float(radius * std::exp(random.uniform(std::log(0.05), std::log(2.0))));
  const glm::vec3 forward = glm::normalize(c.position - c.look_at);  // from the scene to the camera
  const glm::vec3 eye = c.position + forward * c.focal_length;
  const double to_centre = glm::length(centre - eye);
  const double needed =
      angle_between(-forward, centre - eye) + std::asin(std::min(1.0, radius / to_centre));
  const double half_angle = std::min(needed * random.uniform(1.02, 1.5), 80.0 * degrees);
  const double aspect = double(c.width) / double(c.height);
  c.plane_height = float(2.0 * c.focal_length * std::tan(half_angle) / std::min(1.0, aspect));

  // Lights (notes 5.1): S / (4 pi d^2) is the level they bring to the centre.
  const int lights = random.integer(1, std::max(1, limits.max_lights));
  for (int i = 0; i < lights; ++i) {
    Light light;
    const double d = radius * random.uniform(1.2, 4.0);
    light.position = centre + on_sphere(random) * float(d);
    light.colour = {float(random.uniform(0.4, 1.0)), float(random.uniform(0.4, 1.0)),
                    float(random.uniform(0.4, 1.0))};
    light.strength = float(random.uniform(1.0, 4.0) * 4.0 * pi * d * d);
    light.attenuation = gl_attenuation_for(light.strength);
    c.lights.push_back(light);
  }
  c.ambient = float(random.uniform(0.0, 0.3));

  SweepRandom round_draws(seed ^ 0x726f756e64ull, std::uint64_t(index));  // "round": own stream
  if (round_draws.chance(0.5)) {
    constexpr float ambients[] = {0.0f, 0.1f, 0.2f, 0.3f, 0.125f, 0.25f};
    c.round_values = true;
    c.ambient = ambients[round_draws.integer(0, 5)];
    for (Light& light : c.lights) light.colour = round_colour(round_draws);
  }
  return c;
}

void apply_case(const SweepCase& c, Scene& scene) {
  scene.camera.position = c.position;
  look_at(scene.camera, c.look_at);
  scene.camera.focal_length = c.focal_length;
  scene.camera.plane_height = c.plane_height;
  scene.lights = c.lights;
  scene.settings.shading = c.shading;
  scene.settings.width = c.width;
  scene.settings.height = c.height;
  scene.settings.ambient = c.ambient;
  scene.settings.wireframe = false;
}

std::string case_rules(const SweepCase& c) {
  return c.faces == Faces::cull_back ? "gl,faces=cull-back" : "gl";
}

}  // namespace pipediff
