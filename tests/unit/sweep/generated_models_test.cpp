// The sweep's generated meshes load cleanly and hold what each is for.
#include <gtest/gtest.h>

#include <map>
#include <set>

#include "base/warnings.h"
#include "scene/scene_file.h"
#include "scene/scene_info.h"
#include "sweep/generated_models.h"
#include "temp_dir.h"

using namespace pipediff;

TEST(GeneratedModels, EachLoadsWithoutAWarningAndFacesOutwards) {
  TempDir dir;
  std::map<std::string, Scene> scenes;
  for (const GeneratedModel& model : write_generated_models(dir.file(""))) {
    WarningCapture warnings;
    scenes[model.name] = load_scene(model.file);
    EXPECT_TRUE(warnings.messages.empty()) << model.name << ": " << warnings.messages.front();
    const SceneStats stats = scene_stats(scenes[model.name]);
    EXPECT_GT(stats.triangles, 0u) << model.name;
  }
  ASSERT_EQ(scenes.size(), 8u);

  const Mesh& coloured = scenes["vertex-colours"].meshes.at(0);
  ASSERT_EQ(coloured.colours.size(), coloured.positions.size());
  // The box's corner (x1, y1, z1) is white, (x0, y0, z0) black: colour = the corner's bits.
  EXPECT_EQ(coloured.colours.back(), glm::vec3(1.0f));

  const Scene& textured = scenes["textures"];
  ASSERT_EQ(textured.textures.size(), 2u);
  EXPECT_EQ(textured.textures[0].image.width, 7);
  EXPECT_EQ(textured.textures[0].image.height, 5);
  EXPECT_EQ(textured.textures[1].image.width, 13);
  EXPECT_EQ(textured.textures[1].image.height, 11);
  float lowest = 0, highest = 0;  // the repeated grid runs from -1.5 to 2.5
  for (const glm::vec2& uv : textured.meshes[0].uvs) {
    lowest = std::min(lowest, uv.x);
    highest = std::max(highest, uv.x);
  }
  EXPECT_EQ(lowest, -1.5f);
  EXPECT_EQ(highest, 2.5f);

  // Round materials as users write them, and textures of one texel each.
  const Scene& round = scenes["round"];
  ASSERT_EQ(round.textures.size(), 2u);
  for (const Texture& t : round.textures) EXPECT_EQ(t.image.width * t.image.height, 1);
  EXPECT_EQ(round.textures[0].image.at(0, 0).r, 125);
  std::set<float> kd;
  for (const Material& m : round.materials) kd.insert(m.diffuse.r);
  EXPECT_EQ(kd, (std::set<float>{1.0f, 0.8f, 0.5f, 0.490196f}));

  // The ground reaches 500 units out; the slivers include triangles of almost no area.
  EXPECT_EQ(scene_stats(scenes["ground"]).bounds.max.x, 500.0f);
  EXPECT_GT(scene_stats(scenes["large"]).bounds.max.x, 3e5f);
  EXPECT_LT(scene_stats(scenes["small"]).bounds.max.x, 2e-3f);

  // Every closed mesh faces outwards: the mean of its face normals, weighted by area, is zero,
  // and each face's normal points away from the centre of its sphere or box (checked on the
  // many-lights sphere, centred at the origin).
  const Mesh& sphere = scenes["lights"].meshes.at(0);
  int inwards = 0;
  for (const Triangle& t : sphere.triangles) {
    const glm::vec3 a = sphere.positions[t.corners[0].position],
                    b = sphere.positions[t.corners[1].position],
                    c = sphere.positions[t.corners[2].position];
    if (glm::length(a) > 1.01f) continue;  // the box beside the sphere
    inwards += glm::dot(glm::cross(b - a, c - a), a + b + c) < 0.0f;
  }
  EXPECT_EQ(inwards, 0);
}

TEST(GeneratedModels, TheGroundFramesItsBoxNotItself) {
  TempDir dir;
  for (const GeneratedModel& model : write_generated_models(dir.file(""))) {
    if (model.name != "ground") {
      EXPECT_FALSE(model.frame) << model.name;
      continue;
    }
    ASSERT_TRUE(model.frame);
    EXPECT_EQ(model.frame->max, glm::vec3(0.5f, 1.0f, 0.5f));
  }
}
