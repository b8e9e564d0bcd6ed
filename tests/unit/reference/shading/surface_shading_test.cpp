// Gouraud's vertex light worked out once per position (light_positions) must be what
// shade_triangle works out at each corner itself, bit for bit, under every lighting rule; and a
// mesh of several materials, or corners with their own `vn`, must not take it.
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "scene/scene_file.h"
#include "shading/lighting.h"
#include "shading/surface_shading.h"

using namespace pipediff;

namespace {

bool same_bits(glm::vec3 a, glm::vec3 b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Each triangle of each instance shaded with and without the positions' light; the number of
// corners compared.
int compare_corners(const Scene& scene, const PipelineRules& rules, const LightingModel& lighting) {
  int corners = 0;
  for (const Instance& instance : scene.instances) {
    const Mesh& mesh = scene.meshes[instance.mesh];
    const WorldMesh world = to_world(mesh, instance.model_to_world, true);
    std::vector<LightTerms> lit;
    if (world.one_material) {
      lit.resize(world.positions.size());
      light_positions(scene, lighting, rules, mesh, world, 0, lit.size(), lit.data());
    }
    for (const Triangle& t : mesh.triangles) {
      const ShadedTriangle own =
          shade_triangle(scene, lighting, rules, Shading::gouraud, mesh, world, t);
      const ShadedTriangle shared = shade_triangle(scene, lighting, rules, Shading::gouraud, mesh,
                                                   world, t, lit.empty() ? nullptr : lit.data());
      for (int k = 0; k < 3; ++k) {
        EXPECT_TRUE(same_bits(own.corners[k].diffuse_light, shared.corners[k].diffuse_light));
        EXPECT_TRUE(same_bits(own.corners[k].specular_light, shared.corners[k].specular_light));
        ++corners;
      }
    }
  }
  return corners;
}

}  // namespace

TEST(SurfaceShading, PositionsLitOnceGiveEachCornerItsOwnLightBitForBit) {
  const Scene bunny = load_scene(std::string(PIPEDIFF_MODELS_DIR) + "/bunny.obj");
  ASSERT_EQ(bunny.instances.size(), 1u);
  ASSERT_TRUE(to_world(bunny.meshes[0], bunny.instances[0].model_to_world, true).one_material)
      << "the bunny has one material: the test must exercise the shared light";
  for (const Specular specular : {Specular::reflected_ray, Specular::half_vector})
    for (const Falloff falloff : {Falloff::inverse_square, Falloff::gl_attenuation})
      for (const ColourOut colour : {ColourOut::clamp_truncate, ColourOut::clamp_round_even})
        for (const Ambient ambient : {Ambient::floor, Ambient::add}) {
          PipelineRules rules;
          rules.specular = specular;
          rules.falloff = falloff;
          rules.colour_out = colour;
          rules.ambient = ambient;  // with round-even: the colours summed as fixed-function GL
          LightingModel lighting;
          lighting.lights = &bunny.lights;
          lighting.eye = bunny.camera.position;
          lighting.ambient = 0.1f;
          lighting.specular = specular;
          lighting.falloff = falloff;
          lighting.ambient_rule = ambient;
          EXPECT_EQ(compare_corners(bunny, rules, lighting),
                    3 * int(bunny.meshes[0].triangles.size()));
        }
}

TEST(SurfaceShading, SeveralMaterialsOrOwnNormalsKeepTheirOwnLight) {
  // cornell's walls have several materials; the sphere's corners carry `vn`.
  for (const char* spec : {"cornell", "sphere"}) {
    const Scene scene = load_scene(spec);
    LightingModel lighting;
    lighting.lights = &scene.lights;
    lighting.eye = scene.camera.position;
    EXPECT_GT(compare_corners(scene, PipelineRules{}, lighting), 0) << spec;
  }
  const Scene cornell = load_scene("cornell");
  EXPECT_FALSE(to_world(cornell.meshes[0], cornell.instances[0].model_to_world, true).one_material);
}
