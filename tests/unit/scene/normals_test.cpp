// notes 5.2 and 5.5: face normals by the cross product, vertex normals as the mean of faces'.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "scene/normals.h"

using namespace pipediff;

TEST(Normals, FaceNormalOfACounterClockwiseTriangleFacesTheViewer) {
  const glm::vec3 n = face_normal({0, 0, 0}, {1, 0, 0}, {0, 1, 0});  // seen from +z
  EXPECT_FLOAT_EQ(n.z, 1.0f);
  EXPECT_FLOAT_EQ(face_normal({0, 0, 0}, {0, 1, 0}, {1, 0, 0}).z, -1.0f);    // the other order
  EXPECT_EQ(face_normal({0, 0, 0}, {1, 1, 1}, {2, 2, 2}), glm::vec3(0.0f));  // degenerate
}

TEST(Normals, AVertexOnTwoFacesGetsTheMeanOfTheirNormals) {
  // A roof: one face looking +y, one looking +x, sharing the edge from (0,0,0) to (0,0,1).
  // The shared corners get (1, 1, 0) / sqrt(2); the others keep their own face's normal.
  const std::vector<glm::vec3> positions = {{0, 0, 0}, {0, 0, 1}, {-1, 0, 0}, {0, -1, 0}};
  std::vector<Triangle> triangles(2);
  triangles[0].corners = {Corner{0}, Corner{2}, Corner{1}};  // in y = 0, normal +y
  triangles[1].corners = {Corner{0}, Corner{1}, Corner{3}};  // in x = 0, normal +x
  EXPECT_FLOAT_EQ(face_normal(positions[0], positions[2], positions[1]).y, 1.0f);
  EXPECT_FLOAT_EQ(face_normal(positions[0], positions[1], positions[3]).x, 1.0f);
  const auto n = mean_vertex_normals(positions, triangles);
  const float s = 1.0f / std::sqrt(2.0f);
  for (int shared : {0, 1}) {
    EXPECT_NEAR(n[shared].x, s, 1e-6f);
    EXPECT_NEAR(n[shared].y, s, 1e-6f);
    EXPECT_NEAR(n[shared].z, 0.0f, 1e-6f);
  }
  EXPECT_EQ(n[2], glm::vec3(0, 1, 0));
  EXPECT_EQ(n[3], glm::vec3(1, 0, 0));
}

TEST(Normals, UnitFaceNormalsVoteEquallyWhateverTheirArea) {
  // The mean of the unit normals, not weighted by area: a tiny face counts as much as a big one.
  const std::vector<glm::vec3> positions = {
      {0, 0, 0}, {100, 0, 0}, {0, 0, -100}, {0, 0.01f, 0.01f}};
  std::vector<Triangle> triangles(2);
  triangles[0].corners = {Corner{0}, Corner{1}, Corner{2}};  // big, normal +y
  // Tiny: (0, 0.01, 0.01) x (100, 0, 0) = (0, 1, -1), so its unit normal is (0, 1, -1) / sqrt 2.
  triangles[1].corners = {Corner{0}, Corner{3}, Corner{1}};
  const auto n = mean_vertex_normals(positions, triangles);
  const glm::vec3 tiny = glm::vec3(0, 1, -1) / std::sqrt(2.0f);
  const glm::vec3 expected = glm::normalize(glm::vec3(0, 1, 0) + tiny);
  EXPECT_NEAR(n[0].y, expected.y, 1e-5f);
  EXPECT_NEAR(n[0].z, expected.z, 1e-5f);
}
