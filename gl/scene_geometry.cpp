// Building the GL side's triangle list from the scene.
#include "scene_geometry.h"

#include <algorithm>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "scene/normals.h"

namespace pipediff {

SceneGeometry build_scene_geometry(const Scene& scene, const std::vector<bool>& culled) {
  SceneGeometry geometry;
  std::uint32_t scene_index = 0;
  // Lines and points take the ids after every triangle's, instance by instance (cpu_raster.cpp);
  // their vertices go after the triangles'.
  std::uint32_t other_index = 0;
  for (const Instance& instance : scene.instances)
    other_index += std::uint32_t(scene.meshes[instance.mesh].triangles.size());
  geometry.vertices.reserve(3 * std::size_t(other_index));  // grown once: 267 MB for bunnies
  std::vector<GlVertex> others;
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
      if (culled[id]) continue;  // notes 3.5
      glm::vec3 p[3];
      for (int k = 0; k < 3; ++k) p[k] = world[triangle.corners[k].position];

      if (geometry.runs.empty() || geometry.runs.back().material != triangle.material) {
        geometry.runs.push_back({triangle.material, int(geometry.vertices.size() / 3), 0});
      }
      ++geometry.runs.back().triangle_count;

      const Material& material = material_of(scene, triangle.material);
      const glm::vec3 face = face_normal(p[0], p[1], p[2]);
      const glm::vec3 centroid = (p[0] + p[1] + p[2]) / 3.0f;
      const glm::vec3 face_base = face_mean_base(material, mesh, triangle);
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
        v.base = corner_base(material, mesh, corner);
        v.face_base = face_base;
        v.primitive = id;
        geometry.vertices.push_back(v);
      }
    }

    auto unlit_vertex = [&](int position, std::uint32_t id) {
      GlVertex v;
      v.position = world[position];
      v.base = v.face_base = default_material().diffuse * vertex_colour(mesh, position);
      v.primitive = id;
      others.push_back(v);
    };
    if (!mesh.lines.empty()) {
      geometry.unlit.push_back({true, int(others.size()), int(2 * mesh.lines.size())});
      for (const auto& segment : mesh.lines) {
        const std::uint32_t id = other_index++;
        unlit_vertex(segment[0], id);
        unlit_vertex(segment[1], id);
      }
    }
    if (!mesh.points.empty()) {
      geometry.unlit.push_back({false, int(others.size()), int(mesh.points.size())});
      for (int position : mesh.points) unlit_vertex(position, other_index++);
    }
  }
  for (UnlitRun& run : geometry.unlit) run.first_vertex += int(geometry.vertices.size());
  geometry.vertices.insert(geometry.vertices.end(), others.begin(), others.end());
  return geometry;
}

}  // namespace pipediff
