// The primitive ids every pipeline writes into Frame::primitive, one convention for all: the
// triangles of every instance in scene order first, then, instance by instance, each mesh's
// lines and then its points. describe_primitive turns an id back into where it came from.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "scene/scene.h"

namespace pipediff {

struct PrimitiveOrigin {
  enum class Kind { triangle, line, point } kind = Kind::triangle;
  int instance = 0;   // index into Scene::instances
  int mesh = 0;       // index into Scene::meshes
  int element = 0;    // the triangle, line segment or point within its mesh
  int material = -1;  // triangles: index into Scene::materials (-1: the default material)
};

// Where primitive `id` came from; nullopt for Frame::no_primitive or an id past the scene's.
std::optional<PrimitiveOrigin> describe_primitive(const Scene& scene, std::uint32_t id);

// "triangle 12 of cornell.obj (instance 0), material leftWall", for people.
std::string primitive_label(const Scene& scene, const PrimitiveOrigin& origin);

}  // namespace pipediff
