// The sweep's random views: drawn from the seed and index alone, within the documented ranges,
// and always with the whole frame in the picture (checked with GLM's look-at and the notes'
// projection formula written out here, not the camera code's).
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include <glm/gtc/matrix_transform.hpp>

#include "sweep/random.h"
#include "sweep/random_view.h"

using namespace pipediff;

namespace {

Bounds box(glm::vec3 lo, glm::vec3 hi) {
  Bounds b;
  b.add(lo);
  b.add(hi);
  return b;
}

// Random boxes of every scale and place, the sweep's own model corpus in miniature.
Bounds random_box(int i) {
  SweepRandom r(99, std::uint64_t(i));
  const double scale = std::pow(10.0, r.uniform(-4.0, 5.0));
  const glm::vec3 centre =
      glm::vec3(float(r.uniform(-3, 3)), float(r.uniform(-3, 3)), float(r.uniform(-3, 3))) *
      float(scale * 10);
  const glm::vec3 half(float(scale * r.uniform(0.01, 1)), float(scale * r.uniform(0.01, 1)),
                       float(scale * r.uniform(0.01, 1)));
  return box(centre - half, centre + half);
}

}  // namespace

TEST(SweepRandom, TheSameSeedAndIndexGiveTheSameNumbers) {
  SweepRandom a(5, 17), b(5, 17), c(5, 18), d(6, 17);
  for (int i = 0; i < 100; ++i) {
    const double x = a.uniform(0, 1);
    EXPECT_EQ(x, b.uniform(0, 1));
    EXPECT_GE(x, 0.0);
    EXPECT_LT(x, 1.0);
  }
  EXPECT_NE(c.uniform(0, 1), d.uniform(0, 1));
  // mt19937_64's 10000th output is fixed by the C++ standard: the engine is the standard one.
  std::mt19937_64 standard;
  standard.discard(9999);
  EXPECT_EQ(standard(), 9981545732273789042ull);
}

TEST(SweepRandom, IntegersCoverTheirRangeInclusive) {
  SweepRandom r(1, 2);
  std::set<int> seen;
  for (int i = 0; i < 1000; ++i) seen.insert(r.integer(3, 7));
  EXPECT_EQ(seen, (std::set<int>{3, 4, 5, 6, 7}));
}

TEST(RandomCase, DrawnFromTheSeedAndIndexAlone) {
  CaseLimits limits;
  limits.frame = box({-1, -1, -1}, {1, 1, 1});
  const SweepCase a = random_case(3, 41, limits), b = random_case(3, 41, limits);
  EXPECT_EQ(a.position, b.position);
  EXPECT_EQ(a.look_at, b.look_at);
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.lights.size(), b.lights.size());
  EXPECT_NE(random_case(3, 42, limits).position, a.position);
  EXPECT_NE(random_case(4, 41, limits).position, a.position);
}

TEST(RandomCase, StaysWithinTheDocumentedRanges) {
  std::set<std::string> combinations;
  for (int i = 0; i < 2000; ++i) {
    CaseLimits limits;
    limits.frame = random_box(i);
    limits.max_lights = 1 + i % 6;
    const SweepCase c = random_case(11, i, limits);
    const glm::vec3 centre = limits.frame.centre();
    const float radius = 0.5f * glm::length(limits.frame.max - limits.frame.min);
    const glm::vec3 offset = c.position - centre;
    const double distance = glm::length(offset) / radius;
    EXPECT_GE(distance, 1.6 * 0.9999);
    EXPECT_LE(distance, 4.0 * 1.0001);
    const double elevation = std::asin(offset.y / glm::length(offset)) * 180.0 / 3.14159265358979;
    EXPECT_LE(std::abs(elevation), 60.0 + 1e-3);
    EXPECT_LE(glm::length(c.look_at - centre), 0.25f * radius * 1.0001f);
    EXPECT_GE(c.width, 160);
    EXPECT_LE(c.width, 480);
    EXPECT_GE(c.height, 160);
    EXPECT_LE(c.height, 480);
    EXPECT_GE(c.ambient, 0.0f);
    EXPECT_LE(c.ambient, 0.3f);
    EXPECT_GE(int(c.lights.size()), 1);
    EXPECT_LE(int(c.lights.size()), limits.max_lights);
    for (const Light& light : c.lights) {
      const double d = glm::length(light.position - centre);
      // notes 5.1: S / (4 pi d^2) at the centre is 1 to 4.
      const double level = light.strength / (4.0 * 3.14159265358979 * d * d);
      EXPECT_GE(level, 1.0 * 0.999);
      EXPECT_LE(level, 4.0 * 1.001);
      EXPECT_EQ(light.attenuation, gl_attenuation_for(light.strength));
    }
    EXPECT_FALSE(c.pipeline == "gl-fixed" && c.shading == Shading::phong);  // GL 2.1 has none
    combinations.insert(c.pipeline + std::to_string(int(c.shading)) + std::to_string(int(c.faces)));
  }
  EXPECT_EQ(combinations.size(), 10u);  // gl-shader 3 shadings x 2 faces, gl-fixed 2 x 2
}

TEST(RandomCase, KeepsTheWholeFrameInThePicture) {
  for (int i = 0; i < 2000; ++i) {
    CaseLimits limits;
    limits.frame = random_box(i);
    const SweepCase c = random_case(12, i, limits);
    // Camera space from GLM's look-at (it looks down -z, as the notes' camera does).
    const glm::mat4 view = glm::lookAt(c.position, c.look_at, glm::vec3(0, 1, 0));
    const float ppu = float(c.height) / c.plane_height, f = c.focal_length;
    for (int k = 0; k < 8; ++k) {
      const glm::vec3 corner(k & 1 ? limits.frame.max.x : limits.frame.min.x,
                             k & 2 ? limits.frame.max.y : limits.frame.min.y,
                             k & 4 ? limits.frame.max.z : limits.frame.min.z);
      const glm::vec3 p = glm::vec3(view * glm::vec4(corner, 1.0f));
      ASSERT_LT(p.z, 0.0f) << "case " << i << ": a corner behind the camera";
      // notes 3.4: x' = f x / (f - z) in world units, times pixels per unit, from the centre.
      const double x = f * p.x / (f - p.z) * ppu + 0.5 * c.width;
      const double y = 0.5 * c.height - f * p.y / (f - p.z) * ppu;
      EXPECT_GE(x, -0.5) << "case " << i << " corner " << k;
      EXPECT_LE(x, c.width - 0.5) << "case " << i << " corner " << k;
      EXPECT_GE(y, -0.5) << "case " << i << " corner " << k;
      EXPECT_LE(y, c.height - 0.5) << "case " << i << " corner " << k;
    }
  }
}

TEST(RandomCase, AModelGlFixedCannotDrawGoesToGlShaderInTheSameView) {
  // A model with a specular exponent past fixed-function GL's 128: every case is gl-shader's,
  // and the rest of each case is what it would have been (the same numbers are drawn).
  CaseLimits both, shader_only;
  both.frame = shader_only.frame = box({-1, -1, -1}, {1, 1, 1});
  shader_only.gl_fixed = false;
  int fixed = 0;
  for (int i = 0; i < 200; ++i) {
    const SweepCase a = random_case(5, i, both), b = random_case(5, i, shader_only);
    fixed += a.pipeline == "gl-fixed";
    EXPECT_EQ(b.pipeline, "gl-shader");
    EXPECT_EQ(a.position, b.position);
    EXPECT_EQ(a.width, b.width);
    EXPECT_EQ(a.lights.size(), b.lights.size());
    EXPECT_EQ(a.ambient, b.ambient);
  }
  EXPECT_GT(fixed, 60);  // about half, with both allowed
}
