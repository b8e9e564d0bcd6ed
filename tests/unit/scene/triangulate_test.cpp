// Polygon triangulation: fans for convex faces, ear clipping for concave ones. The check is
// independent of the cutting: the triangles' areas must add up to the polygon's own area by
// Newell's formula, which a fan over a notch exceeds.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include <glm/geometric.hpp>

#include "base/warnings.h"
#include "scene/obj_loader.h"
#include "scene/scene.h"
#include "scene/triangulate.h"

using namespace pipediff;

namespace {

float polygon_area(const std::vector<glm::vec3>& p) {
  glm::vec3 twice(0.0f);
  for (std::size_t i = 0; i < p.size(); ++i) twice += glm::cross(p[i], p[(i + 1) % p.size()]);
  return glm::length(twice) / 2.0f;
}

float triangles_area(const std::vector<glm::vec3>& p, const std::vector<std::array<int, 3>>& t) {
  float area = 0.0f;
  for (const auto& [a, b, c] : t) area += glm::length(glm::cross(p[b] - p[a], p[c] - p[a])) / 2.0f;
  return area;
}

}  // namespace

TEST(Triangulate, AQuadIsAFanAroundItsFirstCorner) {
  const std::vector<glm::vec3> quad = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  const auto t = triangulate_polygon(quad);
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[0], (std::array<int, 3>{0, 1, 2}));
  EXPECT_EQ(t[1], (std::array<int, 3>{0, 2, 3}));
}

TEST(Triangulate, AnLShapeIsCutWithoutCoveringItsNotch) {
  // An L of area 3 (a 2 x 2 square less a unit square), in the y-z plane, wound either way.
  std::vector<glm::vec3> l_shape = {{0, 0, 0}, {0, 2, 0}, {0, 2, 1},
                                    {0, 1, 1}, {0, 1, 2}, {0, 0, 2}};
  for (int pass = 0; pass < 2; ++pass) {
    const auto t = triangulate_polygon(l_shape);
    EXPECT_EQ(t.size(), 4u);
    EXPECT_NEAR(polygon_area(l_shape), 3.0f, 1e-6f);
    EXPECT_NEAR(triangles_area(l_shape, t), 3.0f, 1e-5f);
    std::reverse(l_shape.begin(), l_shape.end());
  }
}

TEST(Triangulate, TheConcavePolygonOfAssimpTestModels) {
  // concave_polygon.obj is one face of 66 corners (`grep '^f'` and counting its fields).
  Scene scene;
  WarningCapture quiet;
  load_obj("/usr/share/assimp/models/OBJ/concave_polygon.obj", scene);
  const Mesh& mesh = scene.meshes[0];
  ASSERT_EQ(mesh.triangles.size(), 64u);
  float area = 0.0f;
  for (const Triangle& t : mesh.triangles) {
    const glm::vec3 a = mesh.positions[t.corners[0].position],
                    b = mesh.positions[t.corners[1].position],
                    c = mesh.positions[t.corners[2].position];
    area += glm::length(glm::cross(b - a, c - a)) / 2.0f;
  }
  // The polygon's own area from the file's face line, independently of the triangles.
  std::vector<glm::vec3> face;
  std::ifstream in("/usr/share/assimp/models/OBJ/concave_polygon.obj");
  std::vector<glm::vec3> vertices;
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (keyword == "v") {
      glm::vec3 v;
      words >> v.x >> v.y >> v.z;
      vertices.push_back(v);
    } else if (keyword == "f") {
      for (std::string corner; words >> corner;) face.push_back(vertices[std::stoi(corner) - 1]);
    }
  }
  ASSERT_EQ(face.size(), 66u);
  EXPECT_NEAR(area, polygon_area(face), 1e-3f * polygon_area(face));
}
