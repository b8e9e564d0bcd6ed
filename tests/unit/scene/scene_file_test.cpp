// Scene files, built-in scenes and framing of bare models.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <string_view>
#include <utility>
#include <vector>

#include "base/error.h"
#include "base/warnings.h"
#include "scene/camera.h"
#include "scene/scene_file.h"
#include "scene/scene_info.h"

using namespace pipediff;
namespace fs = std::filesystem;

namespace {

std::string write_temp(const std::string& name, const std::string& text) {
  const fs::path dir = fs::path(::testing::TempDir()) / "pipediff-scene-tests";
  fs::create_directories(dir);
  const fs::path path = dir / name;
  std::ofstream(path) << text;
  return path.string();
}

std::string error_of(const std::string& spec) {
  try {
    load_scene(spec);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(SceneFile, CornellBoxFromItsPublishedMeasurements) {
  const Scene scene = load_scene("cornell");
  const SceneStats stats = scene_stats(scene);
  // 19 quads: floor, back wall, two side walls, the ceiling in four pieces around the light,
  // the light, and five faces of each block; two triangles each.
  EXPECT_EQ(stats.triangles, 38u);
  // Millimetres scaled to metres: the widest published x is 556.0, y 548.8, z 559.2.
  EXPECT_NEAR(stats.bounds.max.x, 0.556f, 1e-6f);
  EXPECT_NEAR(stats.bounds.max.y, 0.5488f, 1e-6f);
  EXPECT_NEAR(stats.bounds.max.z, 0.5592f, 1e-6f);
  EXPECT_NEAR(stats.bounds.min.x, 0.0f, 1e-6f);
  EXPECT_EQ(scene.lights.size(), 1u);
  EXPECT_FLOAT_EQ(scene.camera.focal_length, 0.035f);
}

TEST(SceneFile, EveryBuiltinSceneLoads) {
  const auto names = builtin_scene_names();
  for (const char* expected : {"cornell", "cornell-textured", "sphere"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), expected), names.end()) << expected;
  }
  for (const std::string& name : names) {
    const Scene scene = load_scene(name);
    EXPECT_GT(scene_stats(scene).triangles, 0u) << name;
  }
  EXPECT_EQ(load_scene("cornell-textured").textures.size(), 2u);
}

TEST(SceneFile, ABareModelIsFramedByTheCamera) {
  // A box well away from the origin: every corner must project inside the image, in front.
  const std::string obj = write_temp("offset_box.obj",
                                     "v 10 20 30\nv 14 20 30\nv 14 23 30\nv 10 23 30\n"
                                     "v 10 20 35\nv 14 20 35\nv 14 23 35\nv 10 23 35\n"
                                     "f 1 2 3 4\nf 5 6 7 8\nf 1 5 8 4\n");
  const Scene scene = load_scene(obj);
  ASSERT_EQ(scene.lights.size(), 1u);
  // notes 3.4 by hand: u = f x / (f + |z|), pixel = 256 + (512 / plane height) u, y flipped.
  const float f = scene.camera.focal_length, scale = 512.0f / scene.camera.plane_height;
  for (glm::vec3 p : scene.meshes[0].positions) {
    const glm::vec3 c = world_to_camera(scene.camera, p);
    EXPECT_FALSE(behind_camera(c));
    const glm::vec2 pixel(256.0f + scale * f * c.x / (f + std::abs(c.z)),
                          256.0f - scale * f * c.y / (f + std::abs(c.z)));
    EXPECT_GT(pixel.x, 0.0f);
    EXPECT_LT(pixel.x, 512.0f);
    EXPECT_GT(pixel.y, 0.0f);
    EXPECT_LT(pixel.y, 512.0f);
  }
}

TEST(SceneFile, TransformsScaleRotateThenTranslate) {
  const std::string obj = write_temp("point.obj", "v 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\n");
  const std::string json = write_temp(
      "transformed.json",
      R"({"models": [{"file": "point.obj", "scale": 2, "rotate": [0, 0, 90], "translate": [5, 0, 0]}],
          "camera": {"position": [0, 0, 10], "look_at": [0, 0, 0]}, "lights": []})");
  const Scene scene = load_scene(json);
  // (1, 0, 0) scaled to (2, 0, 0), turned 90 degrees about z to (0, 2, 0), moved to (5, 2, 0).
  const glm::vec4 p = scene.instances[0].model_to_world * glm::vec4(1, 0, 0, 1);
  EXPECT_NEAR(p.x, 5.0f, 1e-5f);
  EXPECT_NEAR(p.y, 2.0f, 1e-5f);
  EXPECT_NEAR(p.z, 0.0f, 1e-5f);
}

TEST(SceneFile, BadScenesNameTheFileAndTheProblem) {
  EXPECT_NE(error_of("no-such-scene").find("not a scene"), std::string::npos);
  const std::string broken =
      write_temp("broken.json", "{\n  \"models\": [\n    {\"file\": }\n]}\n");
  const std::string message = error_of(broken);
  EXPECT_NE(message.find("broken.json"), std::string::npos) << message;
  EXPECT_NE(message.find("broken.json:3:"), std::string::npos) << message;
  const std::string missing =
      write_temp("missing_model.json", R"({"models": [{"file": "nowhere.obj"}]})");
  EXPECT_NE(error_of(missing).find("nowhere.obj"), std::string::npos) << error_of(missing);
  const std::string huge =
      write_temp("huge.json", R"({"models": [{"file": "point.obj"}], "width": 100000})");
  EXPECT_NE(error_of(huge).find("out of range"), std::string::npos) << error_of(huge);
  const std::string shading =
      write_temp("shading.json", R"({"models": [{"file": "point.obj"}], "shading": "toon"})");
  EXPECT_NE(error_of(shading).find("unknown shading 'toon'"), std::string::npos);
  EXPECT_NE(error_of(::testing::TempDir() + "/").find("not a scene"), std::string::npos);
}

TEST(SceneFile, NumbersOutOfRangeAndBadOrientationsNameTheFile) {
  write_temp("point.obj", "v 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\n");
  // nlohmann refuses 1e400 with out_of_range, not a parse error: still one line, the file named.
  const std::string overflow =
      write_temp("overflow.json", R"({"models": [{"file": "point.obj"}], "ambient": 1e400})");
  EXPECT_NE(error_of(overflow).find("overflow.json: not valid JSON: number overflow"),
            std::string::npos)
      << error_of(overflow);
  const std::string wide = write_temp(
      "wide.json", R"({"models": [{"file": "point.obj"}], "width": 2147483648, "height": 1})");
  EXPECT_NE(error_of(wide).find("2147483648x1 is out of range"), std::string::npos)
      << error_of(wide);
  // notes 2.2: [r, u, f] unit, at right angles, f = r x u. A repeated, a scaled and a mirrored
  // basis are refused; a rotated one (about y by 90 degrees, by hand) is taken as it is.
  for (const char* orientation : {"[[1,0,0],[1,0,0],[0,0,1]]", "[[2,0,0],[0,1,0],[0,0,1]]",
                                  "[[1,0,0],[0,1,0],[0,0,-1]]", "[[0,0,0],[0,0,0],[0,0,0]]"}) {
    const std::string bad = write_temp(
        "orientation.json", std::string(R"({"models": [{"file": "point.obj"}], "camera": )") +
                                R"({"position": [0, 0, 4], "orientation": )" + orientation + "}}");
    EXPECT_NE(error_of(bad).find("camera.orientation [r, u, f] must be unit vectors"),
              std::string::npos)
        << orientation << ": " << error_of(bad);
  }
  const std::string turned = write_temp(
      "turned.json", R"({"models": [{"file": "point.obj"}], "camera": {"position": [4, 0, 0],
                        "orientation": [[0,0,-1],[0,1,0],[1,0,0]]}})");
  const Scene scene = load_scene(turned);
  EXPECT_EQ(scene.camera.orientation[0], glm::vec3(0, 0, -1));
  EXPECT_EQ(scene.camera.orientation[2], glm::vec3(1, 0, 0));
}

TEST(SceneFile, UnknownKeysAreReported) {
  write_temp("point.obj", "v 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\n");
  const std::string json =
      write_temp("typo.json", R"({"models": [{"file": "point.obj"}], "lihgts": []})");
  WarningCapture warnings;
  load_scene(json);
  ASSERT_EQ(warnings.messages.size(), 1u);
  EXPECT_NE(warnings.messages[0].find("lihgts"), std::string::npos);
}

TEST(SceneFile, ImageSizeLimits) {
  EXPECT_NO_THROW(check_image_size(1, 1, "t"));
  EXPECT_NO_THROW(check_image_size(16384, 4096, "t"));
  EXPECT_THROW(check_image_size(0, 10, "t"), InputError);
  EXPECT_THROW(check_image_size(16385, 1, "t"), InputError);
  EXPECT_THROW(check_image_size(16384, 16384, "t"), InputError);  // 256 Mi pixels
}

// docs/scene-files.md lists every key the parser reads, where it stands, and nothing else: a key
// added to the parser without a line in the table (or a line for a key it does not read) fails.
TEST(SceneFile, TheDocsTableListsEveryKeyTheParserReads) {
  std::ifstream docs(std::string(PIPEDIFF_SOURCE_DIR) + "/docs/scene-files.md");
  ASSERT_TRUE(docs) << "docs/scene-files.md";
  std::set<std::pair<std::string, std::string>> documented, parsed;
  const std::regex row(R"(^\| `([a-z_]+)` \| ([a-z\[\] ]+) \|)");
  for (std::string line; std::getline(docs, line);) {
    std::smatch m;
    if (std::regex_search(line, m, row)) documented.insert({m[2].str(), m[1].str()});
  }
  for (const SceneFileKeys& place : scene_file_keys()) {
    for (std::string_view key : place.keys)
      parsed.insert({std::string(place.where), std::string(key)});
  }
  EXPECT_EQ(documented, parsed);
  EXPECT_GE(parsed.size(), 20u);
}

// Each listed key is read, not warned of as unknown; a key outside the table is.
TEST(SceneFile, TheListedKeysAreReadAndOthersWarned) {
  const std::string text = R"({
    "description": "every key", "shading": "gouraud", "ambient": 0.2, "background": [0.1, 0.2, 0.3],
    "width": 64, "height": 48,
    "models": [{"file": "cube.obj", "scale": 2, "rotate": [0, 10, 0], "translate": [1, 0, 0]}],
    "camera": {"position": [0, 0, 5], "look_at": [0, 0, 0], "focal_length": 1, "plane_height": 1},
    "lights": [{"position": [0, 5, 5], "colour": [1, 1, 1], "strength": 10, "attenuation": [1, 0, 1]}],
    "kc": 1
  })";
  const std::string folder = ::testing::TempDir() + "/every-key";
  std::filesystem::create_directories(folder);
  std::ofstream(folder + "/cube.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  WarningCapture capture;
  const Scene scene = load_scene_text(text, folder + "/scene.json");
  const std::vector<std::string>& warned = capture.messages;
  ASSERT_EQ(warned.size(), 1u) << (warned.empty() ? "" : warned[0]);
  EXPECT_NE(warned[0].find("unknown key 'kc'"), std::string::npos) << warned[0];
  EXPECT_EQ(scene.settings.width, 64);
  EXPECT_FLOAT_EQ(scene.settings.background.z, 0.3f);
  EXPECT_FLOAT_EQ(scene.lights[0].attenuation.z, 1.0f);
}

TEST(SceneFile, AScaleOfTheWrongShapeSaysANumberOrThree) {
  try {
    const std::string folder = ::testing::TempDir() + "/bad-scale";
    std::filesystem::create_directories(folder);
    std::ofstream(folder + "/x.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    load_scene_text(R"({"models": [{"file": "x.obj", "scale": [1, 2]}]})", folder + "/bad.json");
    FAIL() << "a scale of two numbers was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'scale' must be a number or an array of three numbers"),
              std::string::npos)
        << e.what();
  }
}

// A bare OBJ's fitted camera: from the front (+z), a little above and to the right, for a model
// that shows itself that way; a flat model face on, from the side its faces face.
TEST(SceneFile, AFittedCameraSeesAFlatModelFaceOn) {
  const std::string folder = ::testing::TempDir() + "/fitted";
  std::filesystem::create_directories(folder);
  auto forward_of = [&](const std::string& name, const std::string& obj) {
    std::ofstream(folder + "/" + name) << obj;
    const Scene scene = load_scene(folder + "/" + name);
    return glm::vec3(scene.camera.orientation[2]);  // from the scene towards the camera
  };
  // The floor y = 0, counter-clockwise from above: seen from straight above.
  const glm::vec3 floor =
      forward_of("floor.obj", "v -1 0 1\nv 1 0 1\nv 1 0 -1\nv -1 0 -1\nf 1 2 3 4\n");
  EXPECT_NEAR(floor.y, 1.0f, 1e-5f) << floor.x << " " << floor.y << " " << floor.z;
  // A wall x = 2 facing -x: seen from -x, face on.
  const glm::vec3 wall = forward_of("wall.obj", "v 2 0 0\nv 2 1 0\nv 2 1 1\nv 2 0 1\nf 1 4 3 2\n");
  EXPECT_NEAR(wall.x, -1.0f, 1e-5f) << wall.x << " " << wall.y << " " << wall.z;
  // A cube shows itself from the front: the view the fitted camera always had.
  const glm::vec3 cube =
      forward_of("cube.obj",
                 "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
                 "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n");
  const glm::vec3 front = glm::normalize(glm::vec3(0.4f, 0.3f, 1.0f));
  EXPECT_NEAR(glm::dot(cube, front), 1.0f, 1e-5f);
}

// One parser of sizes for every option, manifest key and script command: digits, an x, digits,
// nothing else, within the render limits (each side 1 to 16384, at most 64 Mi pixels).
TEST(ImageSizes, OneParserOneLimit) {
  struct Case {
    const char* text;
    int width, height;  // 0, 0: refused
  };
  for (const Case& c :
       {Case{"640x480", 640, 480}, Case{"1x1", 1, 1}, Case{"16384x4096", 16384, 4096},
        Case{"8192x8192", 8192, 8192}, Case{"64x", 0, 0}, Case{"x64", 0, 0}, Case{"64", 0, 0},
        Case{"64x64junk", 0, 0}, Case{" 64x64", 0, 0}, Case{"+64x64", 0, 0}, Case{"-1x64", 0, 0},
        Case{"0x64", 0, 0}, Case{"16385x1", 0, 0}, Case{"16384x4097", 0, 0},
        Case{"99999999999999999999x1", 0, 0}, Case{"64X64", 0, 0}, Case{"", 0, 0}}) {
    ImageSize size;
    const std::string problem = image_size_problem(c.text, size);
    if (c.width == 0) {
      EXPECT_FALSE(problem.empty()) << c.text;
      EXPECT_THROW(parse_image_size(c.text, "--size"), InputError) << c.text;
    } else {
      EXPECT_EQ(problem, "") << c.text;
      EXPECT_EQ(size.width, c.width) << c.text;
      EXPECT_EQ(size.height, c.height) << c.text;
    }
  }
  try {
    parse_image_size("64x64junk", "groups[2].sizes");
    FAIL() << "accepted trailing junk";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "groups[2].sizes: '64x64junk' is not WIDTHxHEIGHT, for example 640x480");
  }
}
