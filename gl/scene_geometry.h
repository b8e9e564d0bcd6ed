// The scene as OpenGL draws it: every triangle as three corners in world space, in scene order,
// in runs that share a material, then the OBJ lines and points. The near-plane rule `cull` drops a
// triangle with a vertex behind the camera here, by the test every pipeline uses (near_cull.h,
// notes 3.5).
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "pipeline/clip_space.h"
#include "scene/scene.h"

namespace pipediff {

struct GlVertex {
  glm::vec3 position{0.0f};     // world space
  glm::vec3 normal{0.0f};       // the corner's normal (`vn`, else the mean of notes 5.5)
  glm::vec3 face_normal{0.0f};  // flat shading
  glm::vec3 centroid{0.0f};     // flat shading lights the face here, as cpu-raster does
  glm::vec2 uv{0.0f};
  glm::vec3 base{1.0f};         // Kd times the vertex colour
  glm::vec3 face_base{1.0f};    // flat shading at the centroid: the mean of the corners' bases
  std::uint32_t primitive = 0;  // the triangle's scene-wide index
};

struct MaterialRun {
  int material = -1;
  int first_triangle = 0;
  int triangle_count = 0;
};

// OBJ `l` and `p` elements: drawn unlit in the default material's colour (times the vertex
// colours), as cpu-raster draws them, after every triangle, in cpu-raster's order.
struct UnlitRun {
  bool lines = true;  // GL_LINES (two vertices a segment), else GL_POINTS
  int first_vertex = 0;
  int vertex_count = 0;
};

struct SceneGeometry {
  std::vector<GlVertex> vertices;  // three per triangle, then the lines' and points' vertices
  std::vector<MaterialRun> runs;   // the triangles
  std::vector<UnlitRun> unlit;     // the lines and points
};

// `culled`: the triangles to leave out, by scene-wide index (triangles_culled_by_near_rule).
SceneGeometry build_scene_geometry(const Scene& scene, const std::vector<bool>& culled);

}  // namespace pipediff
