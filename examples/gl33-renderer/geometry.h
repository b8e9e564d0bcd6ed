// The export's models as the vertices GL draws: three a triangle in world space, in the order
// of the primitive ids, in runs of one material; then the OBJ lines and points, unlit.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "export_file.h"
#include "obj_file.h"

namespace gl33 {

struct Vertex {
  glm::vec3 position{0.0f};  // world space
  glm::vec3 normal{0.0f};
  glm::vec3 face_normal{0.0f};
  glm::vec3 centroid{0.0f};
  glm::vec2 uv{0.0f};
  glm::vec3 base{1.0f};
  glm::vec3 face_base{1.0f};
  std::uint32_t id = 0;
};

enum class RunKind { triangles, lines, points };

struct Run {
  RunKind kind = RunKind::triangles;
  int material = -1;  // index into Export::materials; -1 the default material
  int first_vertex = 0;
  int vertex_count = 0;
};

struct Geometry {
  std::vector<Vertex> vertices;
  std::vector<Run> runs;
};

// `meshes`: each model's OBJ, read, by its file. Throws Failure when a model has no file or
// its OBJ holds other numbers of primitives than the export says.
Geometry build_geometry(const Export& scene, const std::map<std::string, ObjMesh>& meshes);

}  // namespace gl33
