// notes 5.1 to 5.4: the lighting equation on hand-computed cases.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include <glm/geometric.hpp>

#include "shading/lighting.h"

using namespace pipediff;

namespace {

constexpr float pi = 3.14159265358979f;

// One white light of strength S = 4 pi d^2 (so the notes' S / (4 pi d^2) is 1 at distance d).
struct OneLight {
  std::vector<Light> lights;
  LightingModel model;
  OneLight(glm::vec3 position, float distance_for_unit, glm::vec3 eye) {
    lights.push_back(
        {position, glm::vec3(1.0f), 4.0f * pi * distance_for_unit * distance_for_unit});
    model.lights = &lights;
    model.eye = eye;
    model.ambient = 0.1f;
  }
};

}  // namespace

TEST(Lighting, ReflectionVectorByHandAndAgainstGlm) {
  // notes 5.3: r = i - 2 (i.n) n. i = (1, -1, 0) onto the floor n = (0, 1, 0) gives (1, 1, 0).
  const glm::vec3 r = reflect_ray(glm::vec3{1, -1, 0}, glm::vec3{0, 1, 0});
  EXPECT_FLOAT_EQ(r.x, 1.0f);
  EXPECT_FLOAT_EQ(r.y, 1.0f);
  EXPECT_FLOAT_EQ(r.z, 0.0f);
  const glm::vec3 i = glm::normalize(glm::vec3(0.3f, -0.8f, 0.2f)),
                  n = glm::normalize(glm::vec3(0.1f, 1, -0.2f));
  const glm::vec3 expected = glm::reflect(i, n);
  const glm::vec3 got = reflect_ray(i, n);
  EXPECT_NEAR(got.x, expected.x, 1e-6f);
  EXPECT_NEAR(got.y, expected.y, 1e-6f);
  EXPECT_NEAR(got.z, expected.z, 1e-6f);
}

TEST(Lighting, ProximityFallsWithTheSquareOfDistance) {
  // notes 5.1: at twice the distance, a quarter of the light. Light straight above: N.L = 1.
  OneLight near({0, 2, 0}, 2.0f, {0, 5, 0});
  near.model.ambient = 0.0f;
  EXPECT_NEAR(light_point(near.model, {0, 0, 0}, {0, 1, 0}, 10).diffuse.x, 1.0f, 1e-5f);
  near.lights[0].position = {0, 4, 0};
  EXPECT_NEAR(light_point(near.model, {0, 0, 0}, {0, 1, 0}, 10).diffuse.x, 0.25f, 1e-5f);
}

TEST(Lighting, GlAttenuationByHand) {
  // 1 / (kc + kl d + kq d^2) with (1, 0.5, 0.25) at d = 2: 1 / (1 + 1 + 1) = 1/3.
  OneLight one({0, 2, 0}, 2.0f, {0, 5, 0});
  one.model.ambient = 0.0f;
  one.model.falloff = Falloff::gl_attenuation;
  one.lights[0].attenuation = {1.0f, 0.5f, 0.25f};
  EXPECT_NEAR(light_point(one.model, {0, 0, 0}, {0, 1, 0}, 10).diffuse.x, 1.0f / 3.0f, 1e-6f);
  // The default for strength S, kq = 4 pi / S, gives 1 / (1 + 4 pi d^2 / S): 1/2 where the
  // notes' S / (4 pi d^2) gives 1.
  one.lights[0].attenuation = gl_attenuation_for(one.lights[0].strength);
  EXPECT_NEAR(light_point(one.model, {0, 0, 0}, {0, 1, 0}, 10).diffuse.x, 0.5f, 1e-6f);
}

TEST(Lighting, AngleOfIncidenceIsTheCosine) {
  // notes 5.2: light 60 degrees from the normal at unit distance: cos 60 = 0.5.
  OneLight one({std::sin(pi / 3), std::cos(pi / 3), 0}, 1.0f, {0, 5, 0});
  one.model.ambient = 0.0f;
  EXPECT_NEAR(light_point(one.model, {0, 0, 0}, {0, 1, 0}, 10).diffuse.x, 0.5f, 1e-5f);
  // Through the surface: nothing.
  one.lights[0].position = {0, -1, 0};
  EXPECT_FLOAT_EQ(light_point(one.model, {0, 0, 0}, {0, 1, 0}, 10).diffuse.x, 0.0f);
}

TEST(Lighting, AmbientIsAFloorOrAnAddition) {
  // notes 5.4, light at 60 degrees: diffuse 0.5. Floor 0.1: max(0.5, 0.1) = 0.5; add: 0.6.
  // Through the surface, diffuse 0: floor gives 0.1, add gives 0.1.
  OneLight one({std::sin(pi / 3), std::cos(pi / 3), 0}, 1.0f, {0, 5, 0});
  EXPECT_NEAR(light_point(one.model, {0, 0, 0}, {0, 1, 0}, 10).diffuse.x, 0.5f, 1e-5f);
  one.model.ambient_rule = Ambient::add;
  EXPECT_NEAR(light_point(one.model, {0, 0, 0}, {0, 1, 0}, 10).diffuse.x, 0.6f, 1e-5f);
  one.lights[0].position = {0, -1, 0};
  EXPECT_NEAR(light_point(one.model, {0, 0, 0}, {0, 1, 0}, 10).diffuse.x, 0.1f, 1e-6f);
  one.model.ambient_rule = Ambient::floor;
  EXPECT_NEAR(light_point(one.model, {0, 0, 0}, {0, 1, 0}, 10).diffuse.x, 0.1f, 1e-6f);
}

TEST(Lighting, ReflectedRaySpecularByHand) {
  // Light at 45 degrees on one side, eye at 45 degrees on the other: R points at the eye,
  // (R.V)^n = 1, times proximity 1. Eye moved to straight above: R.V = cos 45, to the power 2
  // is 0.5.
  const float s = std::sqrt(0.5f);
  OneLight one({-s, s, 0}, 1.0f, {3 * s, 3 * s, 0});
  EXPECT_NEAR(light_point(one.model, {0, 0, 0}, {0, 1, 0}, 2).specular.x, 1.0f, 1e-5f);
  one.model.eye = {0, 3, 0};
  EXPECT_NEAR(light_point(one.model, {0, 0, 0}, {0, 1, 0}, 2).specular.x, 0.5f, 1e-5f);
}

TEST(Lighting, HalfVectorSpecularIsGatedByTheLightsSide) {
  // Light below the surface and the eye where its reflection goes: the notes' reflected ray
  // still gives a highlight; the half-vector model gives none because N.L < 0.
  const glm::vec3 l = glm::normalize(glm::vec3(0.6f, -0.8f, 0));
  OneLight one(l, 1.0f, glm::vec3(-0.6f, -0.8f, 0) * 4.0f);
  EXPECT_NEAR(light_point(one.model, {0, 0, 0}, {0, 1, 0}, 5).specular.x, 1.0f, 1e-5f);
  one.model.specular = Specular::half_vector;
  EXPECT_FLOAT_EQ(light_point(one.model, {0, 0, 0}, {0, 1, 0}, 5).specular.x, 0.0f);
  // Above the surface, with the eye on the mirror direction: H = N, (N.H)^n = 1.
  const float s = std::sqrt(0.5f);
  OneLight above({-s, s, 0}, 1.0f, {3 * s, 3 * s, 0});
  above.model.specular = Specular::half_vector;
  EXPECT_NEAR(light_point(above.model, {0, 0, 0}, {0, 1, 0}, 5).specular.x, 1.0f, 1e-5f);
}

TEST(Lighting, SurfaceColourCombinesBaseAndSpecular) {
  const LightTerms light{{0.5f, 0.5f, 0.5f}, {0.2f, 0.2f, 0.2f}};
  const glm::vec3 c = surface_colour(light, {1.0f, 0.5f, 0.0f}, {1.0f, 1.0f, 1.0f});
  EXPECT_FLOAT_EQ(c.r, 0.7f);
  EXPECT_FLOAT_EQ(c.g, 0.45f);
  EXPECT_FLOAT_EQ(c.b, 0.2f);
}

// light_points runs the equation over eight lanes; each lane must be light_point's answer at its
// point, to the bit, under every rule, with lights at the point itself (distance 0), behind the
// surface and beside it, and shininess 0, 1 and fractional.
TEST(Lighting, EightLanesGiveEachPointsLightBitForBit) {
  std::mt19937 random(20261218);
  std::uniform_real_distribution<float> coordinate(-2.0f, 2.0f);
  auto any_vector = [&] {
    return glm::vec3(coordinate(random), coordinate(random), coordinate(random));
  };
  const glm::vec3 shared_point(0.25f, -0.5f, 1.0f);
  std::vector<Light> lights = {{shared_point, {1.0f, 0.9f, 0.8f}, 20.0f, {1.0f, 0.2f, 0.05f}},
                               {any_vector(), {0.3f, 0.6f, 1.0f}, 7.5f, {0.5f, 0.0f, 1.5f}},
                               {any_vector(), {1.0f, 1.0f, 1.0f}, 1.0f, {1.0f, 0.0f, 0.0f}}};
  auto same_bits = [](glm::vec3 a, glm::vec3 b) { return std::memcmp(&a, &b, sizeof a) == 0; };
  int compared = 0;
  for (Specular specular : {Specular::reflected_ray, Specular::half_vector})
    for (Falloff falloff : {Falloff::inverse_square, Falloff::gl_attenuation})
      for (Ambient ambient : {Ambient::floor, Ambient::add})
        for (float shininess : {0.0f, 1.0f, 12.5f, 64.0f})
          for (int round = 0; round < 50; ++round) {
            LightingModel model;
            model.lights = &lights;
            model.eye = any_vector();
            model.ambient = 0.1f;
            model.specular = specular;
            model.falloff = falloff;
            model.ambient_rule = ambient;
            LaneVec3 positions, normals;
            for (int k = 0; k < Lanes::count; ++k) {
              positions.set(k, k == 3 ? shared_point : any_vector());
              normals.set(k, any_vector());
            }
            const LaneLightTerms lanes = light_points(model, positions, normals, shininess);
            for (int k = 0; k < Lanes::count; ++k) {
              const LightTerms one = light_point(model, positions.at(k), normals.at(k), shininess);
              ASSERT_TRUE(same_bits(lanes.diffuse.at(k), one.diffuse)) << "lane " << k;
              ASSERT_TRUE(same_bits(lanes.specular.at(k), one.specular)) << "lane " << k;
              ++compared;
            }
          }
  EXPECT_EQ(compared, 2 * 2 * 2 * 4 * 50 * Lanes::count);
}
