// Tests of the OBJ and MTL loaders: hand-written OBJ text, small files in a temp dir and in
// tests/data (loader_*), and assimp's test models with counts checked by independent tools.
#include <unistd.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "base/error.h"
#include "base/warnings.h"
#include "scene/obj_loader.h"
#include "temp_dir.h"

namespace pipediff {
namespace {

namespace fs = std::filesystem;

const std::string assimp_obj = "/usr/share/assimp/models/OBJ/";
const std::string test_data = PIPEDIFF_TEST_DATA;

void write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

// Loads OBJ text into a fresh scene and returns the one mesh.
Mesh load_text(const std::string& text, Scene* scene_out = nullptr,
               const std::string& base_dir = "") {
  Scene scene;
  const int index = load_obj_from_string(text, "test.obj", base_dir, scene);
  EXPECT_EQ(index, 0);
  if (scene_out) *scene_out = scene;
  return scene.meshes.at(0);
}

std::vector<int> positions_of(const Triangle& triangle) {
  return {triangle.corners[0].position, triangle.corners[1].position, triangle.corners[2].position};
}

// Expects InputError for `text` at `line` of "test.obj"; returns the message.
std::string expect_error_at(const std::string& text, int line) {
  Scene scene;
  try {
    load_obj_from_string(text, "test.obj", "", scene);
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), "test.obj");
    EXPECT_EQ(error.line(), line) << error.what();
    EXPECT_NE(std::string(error.what()).find("test.obj:" + std::to_string(line) + ":"),
              std::string::npos)
        << error.what();
    return error.what();
  }
  ADD_FAILURE() << "no InputError for:\n" << text;
  return "";
}

bool any_contains(const std::vector<std::string>& messages, const std::string& part) {
  return std::any_of(messages.begin(), messages.end(),
                     [&](const std::string& m) { return m.find(part) != std::string::npos; });
}

const std::string square = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0.5 1.5 0\n";

// --- faces ----------------------------------------------------------------------------------

TEST(ObjLoaderTest, Triangle) {
  const Mesh mesh = load_text("v 1 2 3\nv 4 5 6\nv 7 8 -9.5\nf 1 2 3\n");
  EXPECT_EQ(mesh.name, "test.obj");
  ASSERT_EQ(mesh.positions.size(), 3u);
  EXPECT_EQ(mesh.positions[2], glm::vec3(7, 8, -9.5f));
  ASSERT_EQ(mesh.triangles.size(), 1u);
  EXPECT_EQ(positions_of(mesh.triangles[0]), (std::vector<int>{0, 1, 2}));
  for (const Corner& c : mesh.triangles[0].corners) {
    EXPECT_EQ(c.uv, -1);
    EXPECT_EQ(c.normal, -1);
  }
  EXPECT_EQ(mesh.triangles[0].material, -1);
  EXPECT_TRUE(mesh.colours.empty());
}

TEST(ObjLoaderTest, ConvexQuadAndPentagonAreFans) {
  // The convex pentagon goes round (0,0) (1,0) (1,1) (0.5,1.5) (0,1): corners 1 2 3 5 4.
  const Mesh mesh = load_text(square + "f 1 2 3 4\nf 1 2 3 5 4\n");
  // A quad gives 2 triangles, a pentagon 3: (0 1 2) (0 2 3) and (0 1 2) (0 2 4) (0 4 3).
  ASSERT_EQ(mesh.triangles.size(), 5u);
  EXPECT_EQ(positions_of(mesh.triangles[0]), (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(positions_of(mesh.triangles[1]), (std::vector<int>{0, 2, 3}));
  EXPECT_EQ(positions_of(mesh.triangles[2]), (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(positions_of(mesh.triangles[3]), (std::vector<int>{0, 2, 4}));
  EXPECT_EQ(positions_of(mesh.triangles[4]), (std::vector<int>{0, 4, 3}));
}

TEST(ObjLoaderTest, NegativeIndicesCountBackFromTheLastDefined) {
  const Mesh mesh = load_text(
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvn 0 0 1\n"
      "f -3/-2/-1 -2/-1/-1 -1/-2/-1\n"
      "v 0 0 1\nv 1 0 1\nv 0 1 1\nvn 0 1 0\n"
      "f -3//-1 -2//-2 -1//-1\n");
  ASSERT_EQ(mesh.triangles.size(), 2u);
  const Triangle& first = mesh.triangles[0];
  EXPECT_EQ(positions_of(first), (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(first.corners[0].uv, 0);
  EXPECT_EQ(first.corners[1].uv, 1);
  EXPECT_EQ(first.corners[2].uv, 0);
  EXPECT_EQ(first.corners[0].normal, 0);
  // After three more vertices, -3 -2 -1 are the 4th, 5th and 6th (0-based 3, 4, 5).
  const Triangle& second = mesh.triangles[1];
  EXPECT_EQ(positions_of(second), (std::vector<int>{3, 4, 5}));
  EXPECT_EQ(second.corners[0].normal, 1);
  EXPECT_EQ(second.corners[1].normal, 0);
  EXPECT_EQ(second.corners[0].uv, -1);
}

TEST(ObjLoaderTest, EmptyFieldsAreAbsent) {
  // The course's exporter writes `f 2/ 4/ 1/`: vertex indices 2 4 1, no uv, no normal.
  const Mesh mesh = load_text(square + "vt 0 0\nf 2/ 4/ 1/\nf 1/1/ 2/1/ 3/1/\n");
  ASSERT_EQ(mesh.triangles.size(), 2u);
  EXPECT_EQ(positions_of(mesh.triangles[0]), (std::vector<int>{1, 3, 0}));
  for (const Corner& c : mesh.triangles[0].corners) {
    EXPECT_EQ(c.uv, -1);
    EXPECT_EQ(c.normal, -1);
  }
  EXPECT_EQ(mesh.triangles[1].corners[2].uv, 0);
  EXPECT_EQ(mesh.triangles[1].corners[2].normal, -1);
}

TEST(ObjLoaderTest, AllCornerForms) {
  const Mesh mesh = load_text(square +
                              "vt 0.25 0.75\nvt 0.5\nvn 0 0 2\nvn 3 4 0\n"
                              "f 1 2 3\nf 1/1 2/2 3/1\nf 1//2 2//1 3//2\nf 1/2/1 2/1/2 3/2/1\n");
  ASSERT_EQ(mesh.triangles.size(), 4u);
  EXPECT_EQ(mesh.triangles[1].corners[1].uv, 1);
  EXPECT_EQ(mesh.triangles[1].corners[1].normal, -1);
  EXPECT_EQ(mesh.triangles[2].corners[0].uv, -1);
  EXPECT_EQ(mesh.triangles[2].corners[0].normal, 1);
  EXPECT_EQ(mesh.triangles[3].corners[0].uv, 1);
  EXPECT_EQ(mesh.triangles[3].corners[0].normal, 0);
  // `vt u` alone has v = 0.
  ASSERT_EQ(mesh.uvs.size(), 2u);
  EXPECT_EQ(mesh.uvs[0], glm::vec2(0.25f, 0.75f));
  EXPECT_EQ(mesh.uvs[1], glm::vec2(0.5f, 0.0f));
  // Normals are normalised: (0 0 2) -> (0 0 1); (3 4 0) has length 5 -> (0.6 0.8 0).
  ASSERT_EQ(mesh.normals.size(), 2u);
  EXPECT_EQ(mesh.normals[0], glm::vec3(0, 0, 1));
  EXPECT_NEAR(mesh.normals[1].x, 0.6f, 1e-6f);
  EXPECT_NEAR(mesh.normals[1].y, 0.8f, 1e-6f);
  EXPECT_EQ(mesh.normals[1].z, 0.0f);
}

TEST(ObjLoaderTest, ZeroNormalIsAbsentWithOneWarning) {
  WarningCapture warnings;
  const Mesh mesh = load_text(square +
                              "vn 0 0 0\nvn 0 1 0\nvn 0 0 0\n"
                              "f 1//1 2//2 3//3\n");
  // The zero normals are dropped from mesh.normals; the second OBJ normal becomes index 0.
  ASSERT_EQ(mesh.normals.size(), 1u);
  EXPECT_EQ(mesh.triangles[0].corners[0].normal, -1);
  EXPECT_EQ(mesh.triangles[0].corners[1].normal, 0);
  EXPECT_EQ(mesh.triangles[0].corners[2].normal, -1);
  ASSERT_EQ(warnings.messages.size(), 1u);
  EXPECT_NE(warnings.messages[0].find("test.obj:6:"), std::string::npos) << warnings.messages[0];
}

TEST(ObjLoaderTest, VertexColoursFillEveryPosition) {
  const Mesh mesh = load_text(
      "v 0 0 0 1 0 0\n"
      "v 1 0 0\n"
      "v 0 1 0 0 0.5 0.25\n"
      "f 1 2 3\n");
  ASSERT_EQ(mesh.colours.size(), 3u);
  EXPECT_EQ(mesh.colours[0], glm::vec3(1, 0, 0));
  EXPECT_EQ(mesh.colours[1], glm::vec3(1, 1, 1));  // no colour given: white
  EXPECT_EQ(mesh.colours[2], glm::vec3(0, 0.5f, 0.25f));
  EXPECT_EQ(mesh.positions[2], glm::vec3(0, 1, 0));
}

TEST(ObjLoaderTest, NumberFormats) {
  const Mesh mesh = load_text("v +1 -2. 3.5e2\nv 1E-2 .5 -0\nv 7 8 9 1 # w and a comment\n");
  ASSERT_EQ(mesh.positions.size(), 3u);
  EXPECT_EQ(mesh.positions[0], glm::vec3(1, -2, 350));
  EXPECT_EQ(mesh.positions[1], glm::vec3(0.01f, 0.5f, 0));
  EXPECT_EQ(mesh.positions[2], glm::vec3(7, 8, 9));
}

TEST(ObjLoaderTest, LinesAndPoints) {
  const Mesh mesh = load_text(square + "l 1 2 3\nl 4/1 5/1\np 1 3\np -1\n");
  ASSERT_EQ(mesh.lines.size(), 3u);  // a 3-point polyline is 2 segments, plus 1
  EXPECT_EQ(mesh.lines[0], (std::array<int, 2>{0, 1}));
  EXPECT_EQ(mesh.lines[1], (std::array<int, 2>{1, 2}));
  EXPECT_EQ(mesh.lines[2], (std::array<int, 2>{3, 4}));
  EXPECT_EQ(mesh.points, (std::vector<int>{0, 2, 4}));
  EXPECT_TRUE(mesh.triangles.empty());
}

TEST(ObjLoaderTest, NoGeometryIsNotAnError) {
  const Mesh mesh = load_text("# nothing but a comment\n");
  EXPECT_TRUE(mesh.positions.empty());
  EXPECT_TRUE(mesh.triangles.empty());
  EXPECT_TRUE(load_text("").triangles.empty());
}

TEST(ObjLoaderTest, UnknownStatementsWarnOncePerKeyword) {
  WarningCapture warnings;
  const Mesh mesh = load_text(square +
                              "o thing\ng group one\ns 1\ns off\n"
                              "vp 0.5\nvp 0.25\ncstype bspline\nvp 1\nf 1 2 3\n");
  EXPECT_EQ(mesh.triangles.size(), 1u);
  ASSERT_EQ(warnings.messages.size(), 2u);
  EXPECT_NE(warnings.messages[0].find("test.obj:10:"), std::string::npos) << warnings.messages[0];
  EXPECT_NE(warnings.messages[0].find("'vp'"), std::string::npos);
  EXPECT_NE(warnings.messages[1].find("test.obj:12:"), std::string::npos) << warnings.messages[1];
  EXPECT_NE(warnings.messages[1].find("'cstype'"), std::string::npos);
}

TEST(ObjLoaderTest, CrlfContinuationAndNoFinalNewline) {
  const std::string text =
      "v 0 0 \\\r\n"
      "  0\r\n"
      "v 1 0 0\r\n"
      "v 0 1 0\r\n"
      "f 1 2 \\\r\n"
      "3\r\n"
      "f 1 2 9";  // line 7, no newline: index 9 is out of range
  expect_error_at(text, 7);
  const Mesh mesh = load_text(text.substr(0, text.rfind('\n') + 1) + "f 3 2 1");
  ASSERT_EQ(mesh.positions.size(), 3u);
  EXPECT_EQ(mesh.positions[0], glm::vec3(0, 0, 0));
  ASSERT_EQ(mesh.triangles.size(), 2u);
  EXPECT_EQ(positions_of(mesh.triangles[1]), (std::vector<int>{2, 1, 0}));
}

std::string to_utf16(const std::string& ascii, bool big_endian) {
  std::string out = big_endian ? "\xFE\xFF" : "\xFF\xFE";
  for (char c : ascii) {
    out += big_endian ? '\0' : c;
    out += big_endian ? c : '\0';
  }
  return out;
}

TEST(ObjLoaderTest, Utf16BothByteOrders) {
  const std::string text = "v 0 0 0\r\nv 1 0 0\r\nv 0 1 0\r\nf 1 2 3\r\n";
  for (bool big_endian : {true, false}) {
    const Mesh mesh = load_text(to_utf16(text, big_endian));
    EXPECT_EQ(mesh.positions.size(), 3u);
    EXPECT_EQ(mesh.triangles.size(), 1u);
  }
  expect_error_at(to_utf16("v 0 0 0\nf 1 1 2\n", true), 2);
}

TEST(ObjLoaderTest, VeryLongFace) {
  // One polygon of max_face_corners (1024) corners on one line: a fan of 1022 triangles. One
  // corner more is refused at its line: ear clipping costs up to the cube of the corners.
  auto face_of = [](int corners) {
    std::string text;  // appended piece by piece: GCC 12 warns wrongly on "v " + std::to_string
    for (int i = 0; i < corners; ++i) {
      text += "v ";
      text += std::to_string(i);
      text += " 0 0\n";
    }
    text += "f";
    for (int i = 1; i <= corners; ++i) {
      text += ' ';
      text += std::to_string(i);
    }
    text += '\n';
    return text;
  };
  const Mesh mesh = load_text(face_of(1024));
  ASSERT_EQ(mesh.triangles.size(), 1022u);
  EXPECT_EQ(positions_of(mesh.triangles.back()), (std::vector<int>{0, 1022, 1023}));
  const std::string message = expect_error_at(face_of(1025), 1026);
  EXPECT_NE(message.find("more than 1024 corners"), std::string::npos) << message;
}

// --- errors with line numbers ---------------------------------------------------------------

TEST(ObjLoaderErrorTest, IndexOutOfRangeNamesIndexAndCount) {
  const std::string message = expect_error_at(square + "f 1 2 3\nf 1 2 6\n", 7);
  EXPECT_NE(message.find("6"), std::string::npos);
  EXPECT_NE(message.find("5"), std::string::npos);  // the number of vertices defined
  expect_error_at(square + "f 1 2 -6\n", 6);
  expect_error_at(square + "vt 0 0\nf 1/2 2/1 3/1\n", 7);
  expect_error_at(square + "vn 0 0 1\nf 1//1 2//1 3//2\n", 7);
  expect_error_at(square + "f 1 2 99999999999999999999\n", 6);
}

TEST(ObjLoaderErrorTest, IndexZero) {
  const std::string message = expect_error_at(square + "\n\nf 1 0 2\n", 8);
  EXPECT_NE(message.find("index 0"), std::string::npos) << message;
}

TEST(ObjLoaderErrorTest, NanAndInfiniteCoordinates) {
  expect_error_at("v 0 0 0\nv nan 0 0\n", 2);
  expect_error_at("v 0 0 0\nv 0 inf 0\n", 2);
  expect_error_at("v 0 0 0\nv 0 0 1e39\n", 2);  // beyond float range
  expect_error_at("vn 0 -nan 1\n", 1);
  expect_error_at("# c\nvt 0 infinity\n", 2);
}

TEST(ObjLoaderErrorTest, MalformedNumbers) {
  expect_error_at("v abc 0 0\n", 1);
  expect_error_at("v 0 0 0\nv . 0 0\n", 2);
  expect_error_at("v 0 0\n", 1);
  expect_error_at("v 0 0 0 0 0\n", 1);
  expect_error_at("v 0 0 -\n", 1);
  expect_error_at(square + "f 1 2 3a\n", 6);
  expect_error_at(square + "f 1 2 /3\n", 6);
  expect_error_at(square + "f 1 2 3/1/1/1\n", 6);
  expect_error_at("v 0 0 0\n\\\n\nvn 1 2\n", 4);
}

TEST(ObjLoaderTest, NumbersWithTrailingTextAreReadUpToItWithOneWarning) {
  // assimp's number_formats.obj writes `3.1+e2`: read as 3.1, as assimp and others do.
  Scene scene;
  WarningCapture warnings;
  load_obj_from_string("v 1 2 3.1+e2\nv 1,5 0 0x1\nv 0 0 0\nf 1 2 3\n", "trailing.obj", "", scene);
  ASSERT_EQ(warnings.messages.size(), 1u);
  EXPECT_NE(warnings.messages[0].find("trailing.obj:1: '3.1+e2' read as 3.1"), std::string::npos)
      << warnings.messages[0];
  const auto& p = scene.meshes[0].positions;
  EXPECT_FLOAT_EQ(p[0].z, 3.1f);
  EXPECT_FLOAT_EQ(p[1].x, 1.0f);
  EXPECT_FLOAT_EQ(p[1].z, 0.0f);
}

TEST(ObjLoaderErrorTest, BinaryDataIsRefused) {
  const std::string message = expect_error_at(std::string("v 0 0 0\nv 1 \0\x7f 0\n", 17), 2);
  EXPECT_NE(message.find("binary data"), std::string::npos) << message;
}

TEST(ObjLoaderErrorTest, FacesWithFewerThanThreeCorners) {
  const std::string message = expect_error_at(square + "f 1 2\n", 6);
  EXPECT_NE(message.find("3 corners"), std::string::npos) << message;
  expect_error_at(square + "f\n", 6);
  expect_error_at(square + "l 1\n", 6);
  expect_error_at(square + "p\n", 6);
}

TEST(ObjLoaderErrorTest, MissingFileAndDirectory) {
  TempDir dir;
  Scene scene;
  const std::string missing = dir.file("none.obj");
  try {
    load_obj(missing, scene);
    ADD_FAILURE() << "no error for a missing file";
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), missing);
    EXPECT_EQ(error.line(), 0);
  }
  try {
    load_obj(dir.str(), scene);
    ADD_FAILURE() << "no error for a directory";
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), dir.str());
    EXPECT_NE(std::string(error.what()).find("is a folder, not an OBJ file"), std::string::npos);
  }
  EXPECT_TRUE(scene.meshes.empty());
}

// --- materials and textures -----------------------------------------------------------------

TEST(ObjMaterialTest, MtllibAfterGroupWithSpacesInNames) {
  TempDir dir;
  write_file(dir.file("my materials.mtl"),
             "newmtl  Hard Shiny Plastic  \nKd 0.25 0.5 1\nKs 1 1 1\nNs 400\n"
             "newmtl plain\nKd 0.5\n");
  write_file(dir.file("model.obj"),
             square +
                 "g first group\nmtllib my materials.mtl\nusemtl   Hard Shiny Plastic \n"
                 "f 1 2 3\nusemtl plain\nf 1 3 4\nusemtl\nf 1 4 5\n");
  Scene scene;
  WarningCapture warnings;
  const int index = load_obj(dir.file("model.obj"), scene);
  EXPECT_TRUE(warnings.messages.empty()) << warnings.messages.front();
  ASSERT_EQ(scene.materials.size(), 2u);
  const Material& shiny = scene.materials[0];
  EXPECT_EQ(shiny.name, "Hard Shiny Plastic");
  EXPECT_EQ(shiny.diffuse, glm::vec3(0.25f, 0.5f, 1.0f));
  EXPECT_EQ(shiny.specular, glm::vec3(1.0f));
  EXPECT_EQ(shiny.shininess, 400.0f);
  EXPECT_EQ(shiny.diffuse_texture, -1);
  EXPECT_EQ(scene.materials[1].diffuse, glm::vec3(0.5f));  // one Kd value: grey
  const Mesh& mesh = scene.meshes[index];
  EXPECT_EQ(mesh.name, dir.file("model.obj"));
  EXPECT_EQ(mesh.triangles[0].material, 0);
  EXPECT_EQ(mesh.triangles[1].material, 1);
  EXPECT_EQ(mesh.triangles[2].material, -1);  // a bare usemtl: the default material
}

TEST(ObjMaterialTest, SeveralLibrariesAndMtllibAfterUsemtl) {
  TempDir dir;
  write_file(dir.file("a.mtl"), "newmtl red\nKd 1 0 0\n");
  write_file(dir.file("b.mtl"), "newmtl green\nKd 0 1 0\n");
  write_file(dir.file("c.mtl"), "newmtl blue\nKd 0 0 1\n");
  Scene scene;
  WarningCapture warnings;
  load_obj_from_string(square +
                           "mtllib a.mtl b.mtl\nusemtl green\nf 1 2 3\nusemtl blue\nf 1 3 4\n"
                           "usemtl red\nf 1 4 5\nmtllib c.mtl\n",
                       "m.obj", dir.str(), scene);
  EXPECT_TRUE(warnings.messages.empty());
  ASSERT_EQ(scene.materials.size(), 3u);
  const Mesh& mesh = scene.meshes[0];
  EXPECT_EQ(scene.materials[mesh.triangles[0].material].name, "green");
  EXPECT_EQ(scene.materials[mesh.triangles[1].material].name, "blue");
  EXPECT_EQ(scene.materials[mesh.triangles[2].material].name, "red");
}

TEST(ObjMaterialTest, MissingMtlWarnsAndUsesDefault) {
  TempDir dir;
  Scene scene;
  WarningCapture warnings;
  load_obj_from_string(square + "mtllib gone.mtl\nusemtl red\nf 1 2 3\n", "m.obj", dir.str(),
                       scene);
  EXPECT_EQ(scene.meshes[0].triangles[0].material, -1);
  ASSERT_EQ(warnings.messages.size(), 2u);
  EXPECT_NE(warnings.messages[0].find("m.obj:6:"), std::string::npos) << warnings.messages[0];
  EXPECT_NE(warnings.messages[0].find("gone.mtl"), std::string::npos) << warnings.messages[0];
  EXPECT_NE(warnings.messages[1].find("m.obj:7:"), std::string::npos) << warnings.messages[1];
  EXPECT_NE(warnings.messages[1].find("'red'"), std::string::npos) << warnings.messages[1];
}

TEST(ObjMaterialTest, UnknownUsemtlWarnsOncePerName) {
  TempDir dir;
  write_file(dir.file("a.mtl"), "newmtl red\nKd 1 0 0\n");
  Scene scene;
  WarningCapture warnings;
  load_obj_from_string(square +
                           "mtllib a.mtl\nusemtl blue\nf 1 2 3\nusemtl red\nf 1 2 3\n"
                           "usemtl blue\nf 1 2 3\n",
                       "m.obj", dir.str(), scene);
  const Mesh& mesh = scene.meshes[0];
  EXPECT_EQ(mesh.triangles[0].material, -1);
  EXPECT_EQ(mesh.triangles[1].material, 0);
  EXPECT_EQ(mesh.triangles[2].material, -1);
  ASSERT_EQ(warnings.messages.size(), 1u);
  EXPECT_NE(warnings.messages[0].find("m.obj:7:"), std::string::npos) << warnings.messages[0];
}

TEST(ObjMaterialTest, TexturedFileFromTestData) {
  // tests/data/loader_textured.obj: three materials; two share loader_checker.ppm (once as
  // `-bm 1 -o 0 0 0 -s 1 1 1 loader_checker.ppm`, once as `.\loader_checker.ppm`), the third
  // names a texture that does not exist (loader_textured.mtl line 16).
  Scene scene;
  WarningCapture warnings;
  const int index = load_obj(test_data + "/loader_textured.obj", scene);
  ASSERT_EQ(scene.materials.size(), 3u);
  ASSERT_EQ(scene.textures.size(), 1u);
  const Material& checker = scene.materials[0];
  EXPECT_EQ(checker.name, "checker material");
  EXPECT_EQ(checker.diffuse, glm::vec3(1.0f));
  EXPECT_EQ(checker.specular, glm::vec3(0.5f, 0.25f, 0.0f));
  EXPECT_EQ(checker.shininess, 64.0f);
  EXPECT_EQ(checker.diffuse_texture, 0);
  EXPECT_EQ(scene.materials[1].name, "same texture, Windows path");
  EXPECT_EQ(scene.materials[1].diffuse_texture, 0);
  EXPECT_EQ(scene.materials[2].diffuse_texture, -1);
  EXPECT_EQ(scene.materials[2].diffuse, glm::vec3(0.2f, 0.4f, 0.6f));

  const Texture& texture = scene.textures[0];
  EXPECT_EQ(fs::path(texture.path).filename(), "loader_checker.ppm");
  ASSERT_EQ(texture.image.width, 2);
  ASSERT_EQ(texture.image.height, 2);
  // As written in the file: red, green / blue, white (maxval 255, so no scaling).
  EXPECT_EQ(texture.image.at(0, 0), (Rgba8{255, 0, 0, 255}));
  EXPECT_EQ(texture.image.at(1, 0), (Rgba8{0, 255, 0, 255}));
  EXPECT_EQ(texture.image.at(0, 1), (Rgba8{0, 0, 255, 255}));
  EXPECT_EQ(texture.image.at(1, 1), (Rgba8{255, 255, 255, 255}));

  const Mesh& mesh = scene.meshes[index];
  ASSERT_EQ(mesh.triangles.size(), 4u);  // a quad (2) and two triangles
  EXPECT_EQ(mesh.triangles[0].material, 0);
  EXPECT_EQ(mesh.triangles[1].material, 0);
  EXPECT_EQ(mesh.triangles[2].material, 1);
  EXPECT_EQ(mesh.triangles[3].material, 2);
  EXPECT_EQ(mesh.triangles[0].corners[1].uv, 1);

  ASSERT_EQ(warnings.messages.size(), 1u);
  EXPECT_NE(warnings.messages[0].find("loader_textured.mtl:16:"), std::string::npos)
      << warnings.messages[0];
  EXPECT_NE(warnings.messages[0].find("loader_no_such_texture.png"), std::string::npos)
      << warnings.messages[0];

  // A second OBJ using the same texture reuses it.
  load_obj(test_data + "/loader_textured.obj", scene);
  EXPECT_EQ(scene.materials.size(), 6u);
  EXPECT_EQ(scene.textures.size(), 1u);
  EXPECT_EQ(scene.materials[3].diffuse_texture, 0);
}

TEST(ObjMaterialTest, TextureInSubfolderWithSpacesAndBackslashes) {
  TempDir dir;
  fs::create_directories(dir.file("tex dir"));
  write_file(dir.file("tex dir/my tex.ppm"), "P3 1 1 255 1 2 3\n");
  write_file(dir.file("m.mtl"), "newmtl a\nmap_Kd -clamp on -mm 0 1 tex dir\\my tex.ppm\n");
  Scene scene;
  WarningCapture warnings;
  load_obj_from_string("mtllib m.mtl\n", "m.obj", dir.str(), scene);
  EXPECT_TRUE(warnings.messages.empty());
  ASSERT_EQ(scene.textures.size(), 1u);
  EXPECT_EQ(scene.textures[0].image.at(0, 0), (Rgba8{1, 2, 3, 255}));
  EXPECT_EQ(scene.materials[0].diffuse_texture, 0);
  EXPECT_TRUE(scene.materials[0].clamp_texture);  // -clamp on
}

TEST(ObjMaterialTest, ClampIsTheMapsOwnOption) {
  TempDir dir;
  write_file(dir.file("t.ppm"), "P3 1 1 255 1 2 3\n");
  write_file(dir.file("m.mtl"),
             "newmtl on\nmap_Kd -s 2 2 -clamp on t.ppm\nnewmtl off\nmap_Kd -clamp off t.ppm\n"
             "newmtl plain\nmap_Kd t.ppm\n");
  Scene scene;
  load_obj_from_string("mtllib m.mtl\n", "m.obj", dir.str(), scene);
  ASSERT_EQ(scene.materials.size(), 3u);
  EXPECT_TRUE(scene.materials[0].clamp_texture);
  EXPECT_FALSE(scene.materials[1].clamp_texture);
  EXPECT_FALSE(scene.materials[2].clamp_texture);
  ASSERT_EQ(scene.textures.size(), 1u);  // one image, wrapped two ways
  for (const Material& m : scene.materials) EXPECT_EQ(m.diffuse_texture, 0);
}

TEST(ObjMaterialTest, BrokenTextureWarnsAndRendersWithout) {
  TempDir dir;
  write_file(dir.file("bad.png"), "not a png at all");
  write_file(dir.file("m.mtl"), "# header\nnewmtl a\nKd 1 1 1\nmap_Kd bad.png\n");
  Scene scene;
  WarningCapture warnings;
  load_obj_from_string("mtllib m.mtl\n", "m.obj", dir.str(), scene);
  EXPECT_EQ(scene.materials[0].diffuse_texture, -1);
  EXPECT_TRUE(scene.textures.empty());
  ASSERT_EQ(warnings.messages.size(), 1u);
  EXPECT_NE(warnings.messages[0].find("m.mtl:4:"), std::string::npos) << warnings.messages[0];
  EXPECT_NE(warnings.messages[0].find("bad.png"), std::string::npos) << warnings.messages[0];
}

TEST(ObjMaterialTest, MalformedMtlNumberIsAnErrorAtItsLine) {
  TempDir dir;
  write_file(dir.file("m.mtl"), "newmtl a\nKd 1 1 1\n\nNs high\n");
  Scene scene;
  scene.materials.push_back(Material{"already here"});
  try {
    load_obj_from_string(square + "mtllib m.mtl\n", "m.obj", dir.str(), scene);
    ADD_FAILURE() << "no error for `Ns high`";
  } catch (const InputError& error) {
    EXPECT_EQ(fs::path(error.file()).filename(), "m.mtl");
    EXPECT_EQ(error.line(), 4);
  }
  // The scene is left as it was: the half-read material is gone, nothing was added.
  ASSERT_EQ(scene.materials.size(), 1u);
  EXPECT_EQ(scene.materials[0].name, "already here");
  EXPECT_TRUE(scene.meshes.empty());

  write_file(dir.file("m.mtl"), "newmtl a\nKd 1 nan 1\n");
  EXPECT_THROW(load_obj_from_string("mtllib m.mtl\n", "m.obj", dir.str(), scene), InputError);
  write_file(dir.file("m.mtl"), "newmtl a\nKs 1 1\n");
  EXPECT_THROW(load_obj_from_string("mtllib m.mtl\n", "m.obj", dir.str(), scene), InputError);
}

// --- assimp's test models -------------------------------------------------------------------

Scene load_model(const std::string& path) {
  Scene scene;
  load_obj(path, scene);
  return scene;
}

TEST(ObjModelsTest, Box) {
  // box.obj: `grep -c '^v '` = 8; `grep -c '^f '` = 6, each with 4 corners
  // (`awk '/^f/{print NF-1}'`) -> 6 quads = 12 triangles. First face `f 4 3 2 1`.
  WarningCapture warnings;  // `usemtl Default` without any mtllib
  const Scene scene = load_model(assimp_obj + "box.obj");
  const Mesh& mesh = scene.meshes[0];
  EXPECT_EQ(mesh.positions.size(), 8u);
  EXPECT_EQ(mesh.triangles.size(), 12u);
  EXPECT_EQ(positions_of(mesh.triangles[0]), (std::vector<int>{3, 2, 1}));
  EXPECT_EQ(positions_of(mesh.triangles[1]), (std::vector<int>{3, 1, 0}));
  EXPECT_EQ(mesh.positions[0], glm::vec3(-0.5f, -0.5f, 0.5f));  // the first `v` line
  EXPECT_EQ(mesh.triangles[0].material, -1);
  EXPECT_EQ(warnings.messages.size(), 1u);
}

TEST(ObjModelsTest, BoxUtf16LoadsLikeBox) {
  // `iconv -f UTF-16 -t UTF-8 box_UTF16BE.obj | diff - box.obj` differs only in line endings.
  WarningCapture warnings;
  const Scene utf8 = load_model(assimp_obj + "box.obj");
  const Scene utf16 = load_model(assimp_obj + "box_UTF16BE.obj");
  const Mesh& a = utf8.meshes[0];
  const Mesh& b = utf16.meshes[0];
  EXPECT_EQ(a.positions, b.positions);
  ASSERT_EQ(b.triangles.size(), 12u);
  for (std::size_t i = 0; i < a.triangles.size(); ++i) {
    EXPECT_EQ(positions_of(a.triangles[i]), positions_of(b.triangles[i]));
  }
}

TEST(ObjModelsTest, Spider) {
  // spider.obj, counted with grep -c: 762 `v`, 302 `vt`, 747 `vn`, 1368 `f` (all triangles:
  // `awk '/^f/{print NF-1}' | uniq -c`). One normal is `vn 0.000000 0.000000 0.000000`
  // (line 1560, the 488th vn), so 746 normals remain and the 108 corners that use it (awk
  // over the faces' third field) have none. spider.mtl defines 5 materials, each with its own
  // map_Kd JPEG, all present beside it. Faces per material (awk over usemtl/f): HLeibTex 80,
  // Skin 260, BeinTex 952, Augentex 76.
  WarningCapture warnings;
  const Scene scene = load_model(assimp_obj + "spider.obj");
  const Mesh& mesh = scene.meshes[0];
  EXPECT_EQ(mesh.positions.size(), 762u);
  EXPECT_EQ(mesh.uvs.size(), 302u);
  EXPECT_EQ(mesh.normals.size(), 746u);
  EXPECT_EQ(mesh.triangles.size(), 1368u);
  int corners_without_normal = 0;
  std::map<std::string, int> faces_per_material;
  for (const Triangle& t : mesh.triangles) {
    for (const Corner& c : t.corners) corners_without_normal += c.normal < 0;
    ASSERT_GE(t.material, 0);
    ++faces_per_material[scene.materials[t.material].name];
  }
  EXPECT_EQ(corners_without_normal, 108);
  EXPECT_EQ(faces_per_material,
            (std::map<std::string, int>{
                {"HLeibTex", 80}, {"Skin", 260}, {"BeinTex", 952}, {"Augentex", 76}}));
  ASSERT_EQ(scene.materials.size(), 5u);
  ASSERT_EQ(scene.textures.size(), 5u);
  EXPECT_EQ(scene.materials[0].name, "Skin");
  EXPECT_NEAR(scene.materials[0].diffuse.r, 0.827451f, 1e-6f);
  // SpiderTex.jpg is 249x250 (`identify`); the third material, HLeibTex, uses it.
  const Texture& spider_tex = scene.textures[scene.materials[2].diffuse_texture];
  EXPECT_EQ(fs::path(spider_tex.path).filename(), "SpiderTex.jpg");
  EXPECT_EQ(spider_tex.image.width, 249);
  EXPECT_EQ(spider_tex.image.height, 250);
  ASSERT_EQ(warnings.messages.size(), 1u);  // the zero normal
  EXPECT_NE(warnings.messages[0].find("spider.obj:1560:"), std::string::npos);
}

TEST(ObjModelsTest, CubeMtllibAfterG) {
  // cube_mtllib_after_g.obj (CRLF): `g Object`, then `mtllib cube_mtllib_after_g.mat` (the
  // library beside it is .mtl, so the .mat is missing), `usemtl MyMaterial`; 8 `v`, 6 `vn`,
  // 12 triangular `f` (grep -c).
  WarningCapture warnings;
  const Scene scene = load_model(assimp_obj + "cube_mtllib_after_g.obj");
  const Mesh& mesh = scene.meshes[0];
  EXPECT_EQ(mesh.positions.size(), 8u);
  EXPECT_EQ(mesh.normals.size(), 6u);
  EXPECT_EQ(mesh.triangles.size(), 12u);
  EXPECT_EQ(mesh.triangles[0].corners[0].normal, 1);  // `f  1//2  7//2  5//2`
  EXPECT_EQ(positions_of(mesh.triangles[0]), (std::vector<int>{0, 6, 4}));
  EXPECT_EQ(mesh.triangles[0].material, -1);
  EXPECT_TRUE(any_contains(warnings.messages, "cube_mtllib_after_g.obj:2:"));
  EXPECT_TRUE(any_contains(warnings.messages, "cube_mtllib_after_g.mat"));
}

TEST(ObjModelsTest, SpaceInMaterialName) {
  // space_in_material_name.obj: 64 `v`, 1 `vn`, one concave `f` with 66 corners (awk NF-1)
  // -> 64 triangles; `usemtl  Hard Shiny Plastic White ` names the .mtl's first material
  // (Kd 0.141176 0.184314 0.411765, Ns 400), its only one (`grep -c newmtl` = 1).
  WarningCapture warnings;
  const Scene scene = load_model(assimp_obj + "space_in_material_name.obj");
  const Mesh& mesh = scene.meshes[0];
  EXPECT_TRUE(warnings.messages.empty());
  EXPECT_EQ(mesh.positions.size(), 64u);
  EXPECT_EQ(mesh.triangles.size(), 64u);
  ASSERT_EQ(scene.materials.size(), 1u);
  ASSERT_EQ(mesh.triangles[0].material, 0);
  const Material& material = scene.materials[0];
  EXPECT_EQ(material.name, "Hard Shiny Plastic White");
  EXPECT_NEAR(material.diffuse.b, 0.411765f, 1e-6f);
  EXPECT_EQ(material.shininess, 400.0f);
}

TEST(ObjModelsTest, CubeWithVertexColours) {
  // cube_with_vertexcolors.obj: 8 `v x y z r g b`, 6 `vn`, 12 `f` (the last without a final
  // newline). First vertex colour 0.48627 0.43137 0.47059, last 0.09020 0.00000 0.78431.
  const Scene scene = load_model(assimp_obj + "cube_with_vertexcolors.obj");
  const Mesh& mesh = scene.meshes[0];
  EXPECT_EQ(mesh.positions.size(), 8u);
  EXPECT_EQ(mesh.triangles.size(), 12u);
  ASSERT_EQ(mesh.colours.size(), 8u);
  EXPECT_EQ(mesh.colours[0], glm::vec3(0.48627f, 0.43137f, 0.47059f));
  EXPECT_EQ(mesh.colours[7], glm::vec3(0.09020f, 0.0f, 0.78431f));
  EXPECT_EQ(positions_of(mesh.triangles[11]), (std::vector<int>{1, 7, 3}));  // `f 2//1 8//1 4//1`
}

TEST(ObjModelsTest, ConcavePolygon) {
  // concave_polygon.obj: as space_in_material_name.obj (64 `v`, one 66-corner `f` -> 64
  // triangles, ear clipped: see triangulate_test.cpp for their area) with `usemtl test`.
  const Scene scene = load_model(assimp_obj + "concave_polygon.obj");
  const Mesh& mesh = scene.meshes[0];
  EXPECT_EQ(mesh.positions.size(), 64u);
  EXPECT_EQ(mesh.normals.size(), 1u);
  EXPECT_EQ(mesh.triangles.size(), 64u);
  ASSERT_GE(mesh.triangles[0].material, 0);
  EXPECT_EQ(scene.materials[mesh.triangles[0].material].name, "test");
}

TEST(ObjModelsTest, InvalidModelsLoadOrThrowInputError) {
  WarningCapture warnings;
  int files = 0;
  for (const auto& entry : fs::directory_iterator("/usr/share/assimp/models/invalid")) {
    if (entry.path().extension() != ".obj") continue;
    ++files;
    SCOPED_TRACE(entry.path().string());
    Scene scene;
    try {
      load_obj(entry.path().string(), scene);
    } catch (const InputError&) {
      // An InputError is a fine answer; anything else is not.
    } catch (const std::exception& other) {
      ADD_FAILURE() << "not an InputError: " << other.what();
    }
  }
  EXPECT_EQ(files, 3);  // empty.obj, malformed.obj, malformed2.obj
}

TEST(ObjModelsTest, MalformedThrowsWithItsLine) {
  // malformed.obj line 23 (`grep -n '^f'`): `f 4 12 2 1` with only 8 vertices.
  const std::string path = "/usr/share/assimp/models/invalid/malformed.obj";
  Scene scene;
  try {
    load_obj(path, scene);
    ADD_FAILURE() << "malformed.obj loaded";
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), path);
    EXPECT_EQ(error.line(), 23);
    EXPECT_NE(std::string(error.what()).find("12"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace pipediff
