// Scene counts and world-space bounds.
#include "scene/scene_info.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace pipediff {

void Bounds::add(glm::vec3 p) {
  if (empty) {
    min = max = p;
    empty = false;
  } else {
    min = glm::min(min, p);
    max = glm::max(max, p);
  }
}

SceneStats scene_stats(const Scene& scene) {
  SceneStats stats;
  stats.materials = scene.materials.size();
  stats.textures = scene.textures.size();
  for (const Instance& instance : scene.instances) {
    const Mesh& mesh = scene.meshes[instance.mesh];
    stats.vertices += mesh.positions.size();
    stats.triangles += mesh.triangles.size();
    stats.lines += mesh.lines.size();
    stats.points += mesh.points.size();
    for (const Triangle& t : mesh.triangles) {
      const glm::vec3 a = mesh.positions[t.corners[0].position];
      const glm::vec3 b = mesh.positions[t.corners[1].position];
      const glm::vec3 c = mesh.positions[t.corners[2].position];
      stats.degenerate_triangles += glm::length(glm::cross(b - a, c - a)) == 0.0f;
    }
    for (glm::vec3 p : mesh.positions) {
      stats.bounds.add(glm::vec3(instance.model_to_world * glm::vec4(p, 1.0f)));
    }
  }
  return stats;
}

}  // namespace pipediff
