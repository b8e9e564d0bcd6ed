// Near and far planes from the scene, and GL's depth mapping.
#include "pipeline/depth_range.h"

#include <algorithm>
#include <vector>

#include "scene/camera.h"

namespace pipediff {

DepthRange scene_depth_range(const Scene& scene) {
  bool any = false;
  float nearest = 0.0f, farthest = 0.0f;
  auto include = [&](const Instance& instance, const glm::vec3& position) {
    const glm::vec3 world = glm::vec3(instance.model_to_world * glm::vec4(position, 1.0f));
    const glm::vec3 c = world_to_camera(scene.camera, world);
    if (behind_camera(c)) return;
    const float d = -c.z;
    nearest = any ? std::min(nearest, d) : d;
    farthest = any ? std::max(farthest, d) : d;
    any = true;
  };
  // Every vertex drawn: triangles' corners, and the ends of OBJ lines and points, which GL's
  // clipper would otherwise cut at a plane that cpu-raster does not have. Each position once, at
  // its first use (a position is a corner of about six triangles): the same minimum and maximum,
  // NaN included, as visiting every use in this order.
  std::vector<bool> seen;
  for (const Instance& instance : scene.instances) {
    const Mesh& mesh = scene.meshes[instance.mesh];
    seen.assign(mesh.positions.size(), false);
    auto use = [&](int position) {
      if (seen[position]) return;
      seen[position] = true;
      include(instance, mesh.positions[position]);
    };
    for (const Triangle& t : mesh.triangles)
      for (const Corner& corner : t.corners) use(corner.position);
    for (const auto& line : mesh.lines)
      for (int end : line) use(end);
    for (int point : mesh.points) use(point);
  }
  if (!any) return {};
  // Room either side, so that no corner lands on the range's ends.
  return {0.5f * nearest, 2.0f * std::max(farthest, nearest * 1.001f)};
}

DepthMapping depth_mapping(const DepthRange& range, float f) {
  const float n = range.near_distance, far = range.far_distance;
  const float a = (2.0f * f + n + far) / (far - n);
  return {a, f + n + a * n};
}

float window_depth(const DepthMapping& m, float f, float z) {
  const float ndc = (m.a * z + m.b) / (f - z);
  return 0.5f * ndc + 0.5f;
}

}  // namespace pipediff
