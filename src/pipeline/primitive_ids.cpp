// Primitive ids back to their instance, mesh and element.
#include "pipeline/primitive_ids.h"

namespace pipediff {

std::optional<PrimitiveOrigin> describe_primitive(const Scene& scene, std::uint32_t id) {
  std::uint64_t rest = id;
  for (int i = 0; i < int(scene.instances.size()); ++i) {
    const int mesh = scene.instances[i].mesh;
    const auto& triangles = scene.meshes[mesh].triangles;
    if (rest < triangles.size()) {
      return PrimitiveOrigin{PrimitiveOrigin::Kind::triangle, i, mesh, int(rest),
                             triangles[rest].material};
    }
    rest -= triangles.size();
  }
  for (int i = 0; i < int(scene.instances.size()); ++i) {
    const int mesh = scene.instances[i].mesh;
    const Mesh& m = scene.meshes[mesh];
    if (rest < m.lines.size())
      return PrimitiveOrigin{PrimitiveOrigin::Kind::line, i, mesh, int(rest)};
    rest -= m.lines.size();
    if (rest < m.points.size())
      return PrimitiveOrigin{PrimitiveOrigin::Kind::point, i, mesh, int(rest)};
    rest -= m.points.size();
  }
  return std::nullopt;
}

std::string primitive_label(const Scene& scene, const PrimitiveOrigin& origin) {
  static const char* kinds[] = {"triangle", "line", "point"};
  std::string name = scene.meshes[origin.mesh].name;
  name = name.substr(name.find_last_of('/') + 1);
  std::string label = std::string(kinds[int(origin.kind)]) + " " + std::to_string(origin.element) +
                      " of " + name + " (instance " + std::to_string(origin.instance) + ")";
  if (origin.kind == PrimitiveOrigin::Kind::triangle) {
    label += ", material " + material_of(scene, origin.material).name;
  }
  return label;
}

}  // namespace pipediff
