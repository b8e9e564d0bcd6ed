// Building the GL side's triangle list from the scene.
#include "scene_geometry.h"

#include <algorithm>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "camera.h"
#include "normals.h"

namespace pipediff {

SceneGeometry build_scene_geometry(const Scene& scene, NearPlane near_plane) {
  SceneGeometry geometry;
  float nearest = 0.0f, farthest = 0.0f;
  bool any_in_front = false;
  std::uint32_t scene_index = 0;
  for (const Instance& instance : scene.instances) {
    const Mesh& mesh = scene.meshes[instance.mesh];
    const glm::mat4& m = instance.model_to_world;
    std::vector<glm::vec3> world(mesh.positions.size());
    for (std::size_t i = 0; i < world.size(); ++i)
      world[i] = glm::vec3(m * glm::vec4(mesh.positions[i], 1.0f));
    const glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(m)));
    const std::vector<glm::vec3> mean = mean_vertex_normals(world, mesh.triangles);

    for (const Triangle& triangle : mesh.triangles) {
      const std::uint32_t id = scene_index++;
      glm::vec3 p[3];
      bool behind = false;
      for (int k = 0; k < 3; ++k) {
        p[k] = world[triangle.corners[k].position];
        const glm::vec3 c = world_to_camera(scene.camera, p[k]);
        behind = behind || behind_camera(c);
        if (!behind_camera(c)) {
          const float d = -c.z;
          nearest = any_in_front ? std::min(nearest, d) : d;
          farthest = any_in_front ? std::max(farthest, d) : d;
          any_in_front = true;
        }
      }
      if (behind && near_plane == NearPlane::cull) continue;  // notes 3.5

      if (geometry.runs.empty() || geometry.runs.back().material != triangle.material) {
        geometry.runs.push_back({triangle.material, int(geometry.vertices.size() / 3), 0});
      }
      ++geometry.runs.back().triangle_count;

      const Material& material =
          triangle.material >= 0 ? scene.materials[triangle.material] : default_material();
      const glm::vec3 face = face_normal(p[0], p[1], p[2]);
      const glm::vec3 centroid = (p[0] + p[1] + p[2]) / 3.0f;
      for (int k = 0; k < 3; ++k) {
        const Corner& corner = triangle.corners[k];
        GlVertex v;
        v.position = p[k];
        v.normal = corner.normal >= 0 ? normal_matrix * mesh.normals[corner.normal]
                                      : mean[corner.position];
        if (glm::dot(v.normal, v.normal) == 0.0f) v.normal = face;
        v.face_normal = face;
        v.centroid = centroid;
        v.uv = corner.uv >= 0 ? mesh.uvs[corner.uv] : glm::vec2(0.0f);
        v.base = material.diffuse *
                 (mesh.colours.empty() ? glm::vec3(1.0f) : mesh.colours[corner.position]);
        v.primitive = id;
        geometry.vertices.push_back(v);
      }
    }
  }
  if (any_in_front) {
    geometry.nearest = nearest;
    geometry.farthest = std::max(farthest, nearest * 1.001f);
  }
  return geometry;
}

ClipMapping clip_mapping(const Scene& scene, const SceneGeometry& geometry, int width, int height) {
  const Camera& camera = scene.camera;
  const float f = camera.focal_length;
  // Leave room either side so that no vertex lands on the depth range's ends.
  const float n = 0.5f * geometry.nearest, far = 2.0f * geometry.farthest;
  // With d = -z: ndc z = (b - a d) / (f + d) is 1 at d = n and -1 at d = far.
  const float a = (2.0f * f + n + far) / (far - n);
  const float b = f + n + a * n;
  return {f, f * pixels_per_unit(camera, height), glm::vec2(width, height), a, b};
}

}  // namespace pipediff
