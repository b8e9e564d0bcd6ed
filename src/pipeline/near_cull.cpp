// The near=cull rule's dropped triangles, by camera.h's one behind-the-camera test.
#include "pipeline/near_cull.h"

#include "scene/camera.h"

namespace pipediff {

std::vector<bool> triangles_culled_by_near_rule(const Scene& scene, NearPlane rule) {
  std::vector<bool> culled;
  for (const Instance& instance : scene.instances) {
    const Mesh& mesh = scene.meshes[instance.mesh];
    if (rule == NearPlane::clip) {
      culled.resize(culled.size() + mesh.triangles.size(), false);
      continue;
    }
    std::vector<bool> behind(mesh.positions.size());
    for (std::size_t i = 0; i < behind.size(); ++i) {
      const glm::vec3 world(instance.model_to_world * glm::vec4(mesh.positions[i], 1.0f));
      behind[i] = behind_camera(world_to_camera(scene.camera, world));
    }
    for (const Triangle& triangle : mesh.triangles) {
      culled.push_back(behind[triangle.corners[0].position] ||
                       behind[triangle.corners[1].position] ||
                       behind[triangle.corners[2].position]);
    }
  }
  return culled;
}

}  // namespace pipediff
