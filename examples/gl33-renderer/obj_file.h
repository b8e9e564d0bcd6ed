// A small Wavefront OBJ reader: v (with an optional r g b), vt, vn, f, l, p and usemtl, which is
// all that decides what pipediff draws and how it numbers it. Materials come from the export,
// by the usemtl name, so mtllib is not read.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace gl33 {

struct ObjCorner {
  int position = -1;
  int uv = -1;      // -1: none given
  int normal = -1;  // -1: none given, or a vn of no direction
};

struct ObjTriangle {
  std::array<ObjCorner, 3> corners;
  int material = -1;  // index into ObjMesh::material_names; -1 before any usemtl
};

struct ObjMesh {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> colours;  // one per position when any `v` gave r g b, else empty
  std::vector<glm::vec2> uvs;
  std::vector<glm::vec3> normals;  // unit length
  std::vector<ObjTriangle> triangles;
  std::vector<std::array<int, 2>> lines;  // each `l` polyline cut into segments
  std::vector<int> points;
  // usemtl names in the order of first use, as the export writes names (Latin-1 bytes as UTF-8)
  std::vector<std::string> material_names;
};

// Throws Failure naming the file and line of anything it cannot read.
ObjMesh read_obj(const std::string& path);

}  // namespace gl33
