// The models a sweep draws: scene specs as --scene takes them, and named sets of them.
//   builtin    the built-in scenes (scenes/*.json)
//   assimp     every OBJ of Debian's assimp-testmodels that loads and has something to draw
//   bunny      the Stanford bunny of 58,784 triangles (scripts/setup.sh makes it)
//   generated  the sweep's own meshes (generated_models.h)
//   all        all of the above
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "scene/scene_info.h"

namespace pipediff {

struct SweepModel {
  std::string name;             // for tables: the scene's name or the file's stem
  std::string spec;             // what load_scene takes
  std::optional<Bounds> frame;  // what every view keeps in the picture (default: the bounds)
  int max_lights = 2;
};

// The folder of assimp-testmodels' OBJ files: $PIPEDIFF_ASSIMP_DIR, else Debian's.
std::string assimp_models_dir();

// Resolves `names` (sets and specs) in order, without repeats. Generated meshes are written into
// `generated_folder` when a set asks for them. A model of the assimp set that does not load or
// has nothing to draw (no triangles of any area, lines or points) is left out and named in
// `left_out` with the reason (that corpus holds malformed files on purpose); a spec given by name
// that does not load throws InputError.
std::vector<SweepModel> resolve_sweep_models(const std::vector<std::string>& names,
                                             const std::string& generated_folder,
                                             std::vector<std::string>& left_out);

}  // namespace pipediff
