// Face and vertex normals of notes 5.2 and 5.5.
#include "scene/normals.h"

#include <glm/geometric.hpp>

namespace pipediff {

glm::vec3 face_normal(glm::vec3 a, glm::vec3 b, glm::vec3 c) {
  const glm::vec3 n = glm::cross(b - a, c - a);
  const float length = glm::length(n);
  return length > 0.0f ? n / length : glm::vec3(0.0f);
}

std::vector<glm::vec3> mean_vertex_normals(const std::vector<glm::vec3>& positions,
                                           const std::vector<Triangle>& triangles) {
  std::vector<glm::vec3> sum(positions.size(), glm::vec3(0.0f));
  for (const Triangle& t : triangles) {
    const int i0 = t.corners[0].position, i1 = t.corners[1].position, i2 = t.corners[2].position;
    const glm::vec3 n = face_normal(positions[i0], positions[i1], positions[i2]);
    sum[i0] += n;
    sum[i1] += n;
    sum[i2] += n;
  }
  // Normalising the sum gives the direction of the mean.
  for (glm::vec3& n : sum) {
    const float length = glm::length(n);
    n = length > 0.0f ? n / length : glm::vec3(0.0f);
  }
  return sum;
}

}  // namespace pipediff
