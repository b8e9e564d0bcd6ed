// Our OBJ reader against an independent one: tinyobjloader (Debian's libtinyobjloader-dev) on
// every model of Debian's assimp-testmodels that both accept. Counts must agree: positions,
// texture coordinates and normals; and n - 2 triangles for each face of n corners, counted
// here from the words of each `f` line (tinyobjloader's own triangulation drops triangles of
// concave faces, and it cuts box_longline.obj's face of 936 corners short).
#include <gtest/gtest.h>

#include <tiny_obj_loader.h>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "base/error.h"
#include "base/warnings.h"
#include "scene/obj_loader.h"

using namespace pipediff;
namespace fs = std::filesystem;

TEST(ObjAgainstTinyobj, CountsAgreeOnTheAssimpModels) {
  int compared = 0;
  for (const auto& entry : fs::directory_iterator("/usr/share/assimp/models/OBJ")) {
    if (entry.path().extension() != ".obj") continue;
    const std::string path = entry.path().string();
    tinyobj::attrib_t attrib;
    std::vector<tinyobj::shape_t> shapes;
    std::vector<tinyobj::material_t> materials;
    std::string warnings, errors;
    if (!tinyobj::LoadObj(&attrib, &shapes, &materials, &warnings, &errors, path.c_str(),
                          entry.path().parent_path().string().c_str(), false)) {
      continue;  // tinyobjloader refuses it; nothing independent to compare with
    }
    std::size_t triangles = 0;
    std::ifstream in(path);
    for (std::string line; std::getline(in, line);) {
      std::istringstream words(line);
      std::string word;
      words >> word;
      if (word != "f") continue;
      std::size_t corners = 0;
      while (words >> word) ++corners;
      triangles += corners - 2;
    }
    if (triangles == 0) continue;

    Scene scene;
    WarningCapture quiet;
    try {
      load_obj(path, scene);
    } catch (const InputError& e) {
      ADD_FAILURE() << "tinyobjloader reads " << path << " but we refuse it: " << e.what();
      continue;
    }
    const Mesh& mesh = scene.meshes[0];
    EXPECT_EQ(mesh.positions.size(), attrib.vertices.size() / 3) << path;
    EXPECT_EQ(mesh.uvs.size(), attrib.texcoords.size() / 2) << path;
    EXPECT_EQ(mesh.triangles.size(), triangles) << path;
    // A zero normal is dropped by us with a warning; tinyobjloader keeps it.
    EXPECT_LE(mesh.normals.size(), attrib.normals.size() / 3) << path;
    ++compared;
  }
  // Most of the folder is ordinary OBJ that both readers take.
  EXPECT_GE(compared, 12);
}
