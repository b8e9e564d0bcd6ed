// gl-shader's vertex layout: GlVertex's attributes in location order, written once. The vertex
// array describes them from this table and the program binds their names (raster.vert's `in`s)
// to the same locations, so the two cannot drift apart; tests/unit/gl holds the table to the
// struct and to the shader.
#pragma once

#include <cstddef>

#include "scene_geometry.h"

namespace pipediff {

struct VertexAttribute {
  const char* name;      // raster.vert's `in`
  int size;              // components the array holds
  std::size_t offset;    // in GlVertex
  bool integer = false;  // read as an integer (glVertexAttribIPointer), not a float
};

inline constexpr VertexAttribute vertex_attributes[] = {
    {"position", 3, offsetof(GlVertex, position)},
    {"normal", 3, offsetof(GlVertex, normal)},
    {"face_normal", 3, offsetof(GlVertex, face_normal)},
    {"face_centre", 3, offsetof(GlVertex, centroid)},
    {"texcoord", 2, offsetof(GlVertex, uv)},  // a vec4 in the shader: GL supplies r = 0, q = 1
    {"base", 3, offsetof(GlVertex, base)},
    {"face_base", 3, offsetof(GlVertex, face_base)},
    {"primitive_id", 1, offsetof(GlVertex, primitive), true},
};

}  // namespace pipediff
