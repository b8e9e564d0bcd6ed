// Every triangle of a scene in world space, instance by instance in scene order (the order of
// the scene-wide primitive ids): what a BVH is built over when nothing is culled.
#pragma once

#include <vector>

#include "raytrace/ray.h"
#include "scene/scene.h"

namespace pipediff {

inline std::vector<TriangleVertices> world_triangles(const Scene& scene) {
  std::vector<TriangleVertices> out;
  for (const Instance& instance : scene.instances) {
    const Mesh& mesh = scene.meshes[std::size_t(instance.mesh)];
    for (const Triangle& t : mesh.triangles) {
      TriangleVertices p;
      for (int k = 0; k < 3; ++k)
        p[k] = glm::vec3(instance.model_to_world *
                         glm::vec4(mesh.positions[std::size_t(t.corners[k].position)], 1.0f));
      out.push_back(p);
    }
  }
  return out;
}

}  // namespace pipediff
