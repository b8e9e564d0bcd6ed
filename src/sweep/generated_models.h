// Meshes the sweep makes for what the built-in scenes and assimp-testmodels lack: per-vertex
// colours, textures repeated and looked up at texel edges at sizes of their own, slivers and
// nearly degenerate triangles, a ground that crosses the near plane and the screen's edges,
// very large and very small coordinates, many lights. Each is written as OBJ (with its MTL and
// PPM textures) so that a failing case's scene file can name it.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "scene/scene_info.h"

namespace pipediff {

struct GeneratedModel {
  std::string name;             // "vertex-colours"
  std::string file;             // the OBJ, in the folder given
  std::optional<Bounds> frame;  // the part every view keeps in the picture (default: all of it)
  int max_lights = 2;
};

// Writes every generated model into `folder` (which must exist); throws InputError when a
// file cannot be written.
std::vector<GeneratedModel> write_generated_models(const std::string& folder);

}  // namespace pipediff
