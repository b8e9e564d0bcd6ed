// A failing case's scene file draws exactly the case: loaded again it gives the camera, lights,
// settings and instances that the sweep drew, for a built-in scene (models with transforms), a
// bare OBJ, and a generated model named relative to the scene file.
#include <gtest/gtest.h>

#include <filesystem>

#include "base/input_file.h"
#include "base/output_file.h"
#include "base/warnings.h"
#include "scene/scene_file.h"
#include "sweep/case_scene.h"
#include "sweep/generated_models.h"
#include "temp_dir.h"

using namespace pipediff;

namespace {

void expect_same_view(const Scene& expected, const Scene& loaded) {
  EXPECT_EQ(loaded.camera.position, expected.camera.position);
  EXPECT_EQ(loaded.camera.orientation, expected.camera.orientation);
  EXPECT_EQ(loaded.camera.focal_length, expected.camera.focal_length);
  EXPECT_EQ(loaded.camera.plane_height, expected.camera.plane_height);
  ASSERT_EQ(loaded.lights.size(), expected.lights.size());
  for (std::size_t i = 0; i < loaded.lights.size(); ++i) {
    EXPECT_EQ(loaded.lights[i].position, expected.lights[i].position);
    EXPECT_EQ(loaded.lights[i].colour, expected.lights[i].colour);
    EXPECT_EQ(loaded.lights[i].strength, expected.lights[i].strength);
    EXPECT_EQ(loaded.lights[i].attenuation, expected.lights[i].attenuation);
  }
  EXPECT_EQ(loaded.settings.shading, expected.settings.shading);
  EXPECT_EQ(loaded.settings.width, expected.settings.width);
  EXPECT_EQ(loaded.settings.height, expected.settings.height);
  EXPECT_EQ(loaded.settings.ambient, expected.settings.ambient);
  EXPECT_EQ(loaded.settings.background, expected.settings.background);
  ASSERT_EQ(loaded.instances.size(), expected.instances.size());
  for (std::size_t i = 0; i < loaded.instances.size(); ++i) {
    EXPECT_EQ(loaded.instances[i].model_to_world, expected.instances[i].model_to_world);
  }
}

void check_round_trip(const std::string& spec, const std::string& scene_path,
                      const std::string& root) {
  WarningCapture quiet;  // loader_textured.obj names a missing texture on purpose
  Scene expected = load_scene(spec);
  CaseLimits limits;
  limits.frame = scene_stats(expected).bounds;
  for (int index = 0; index < 20; ++index) {
    const SweepCase c = random_case(8, index, limits);
    apply_case(c, expected);
    write_output_file(scene_path, case_scene_json(spec, c, scene_path, root, "test"));
    SCOPED_TRACE(spec + " case " + std::to_string(index));
    expect_same_view(expected, load_scene(scene_path));
  }
}

}  // namespace

TEST(CaseScene, ABuiltInSceneKeepsItsModelsAndTransforms) {
  TempDir dir;
  check_round_trip("cornell", dir.file("scene.json"), dir.file(""));
  check_round_trip("bunnies", dir.file("scene.json"), dir.file(""));  // 19 transformed models
}

TEST(CaseScene, ABareObjIsNamedByItsAbsolutePath) {
  TempDir dir;
  const std::string obj = PIPEDIFF_TEST_DATA "/loader_textured.obj";
  ASSERT_TRUE(std::filesystem::exists(obj));
  check_round_trip(obj, dir.file("scene.json"), dir.file(""));
  const std::string text = read_input_file(dir.file("scene.json"), "a scene");
  EXPECT_NE(text.find(std::filesystem::absolute(obj).lexically_normal().string()),
            std::string::npos);
}

TEST(CaseScene, AModelOfTheSweepsFolderIsNamedRelativeSoTheFolderCanMove) {
  TempDir dir;
  std::filesystem::create_directories(dir.file("sweep/models"));
  std::filesystem::create_directories(dir.file("sweep/failures/case-0001"));
  const std::vector<GeneratedModel> models = write_generated_models(dir.file("sweep/models"));
  const std::string scene = dir.file("sweep/failures/case-0001/scene.json");
  check_round_trip(models.front().file, scene, dir.file("sweep"));
  EXPECT_NE(
      read_input_file(scene, "a scene").find("\"../../models/" + models.front().name + ".obj\""),
      std::string::npos);
  std::filesystem::rename(dir.file("sweep"), dir.file("moved"));
  EXPECT_NO_THROW(load_scene(dir.file("moved/failures/case-0001/scene.json")));
}

TEST(CaseScene, TheCommandNamesThePipelineAndTheRules) {
  SweepCase c;
  c.pipeline = "gl-fixed";
  c.faces = Faces::cull_back;
  EXPECT_EQ(
      case_diff_command(c, "out/failures/case-0003/scene.json", "out/failures/case-0003/diff"),
      "pipediff diff --scene out/failures/case-0003/scene.json --a cpu-raster --b gl-fixed "
      "--rules gl,faces=cull-back --out out/failures/case-0003/diff");
}
