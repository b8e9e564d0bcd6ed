// Counts and bounds of a scene, for `pipediff info` and for framing a bare model.
#pragma once

#include <cstddef>

#include <glm/vec3.hpp>

#include "scene/scene.h"

namespace pipediff {

struct Bounds {
  glm::vec3 min{0.0f};
  glm::vec3 max{0.0f};
  bool empty = true;
  void add(glm::vec3 p);
  glm::vec3 centre() const { return (min + max) * 0.5f; }
};

struct SceneStats {
  std::size_t vertices = 0;              // positions over all instanced meshes
  std::size_t triangles = 0;             // after triangulation
  std::size_t degenerate_triangles = 0;  // of zero area: no rasteriser draws them
  std::size_t lines = 0;
  std::size_t points = 0;
  std::size_t materials = 0;
  std::size_t textures = 0;
  Bounds bounds;  // world space, over every position of every instance
};

SceneStats scene_stats(const Scene& scene);

}  // namespace pipediff
