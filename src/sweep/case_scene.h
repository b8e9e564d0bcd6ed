// A sweep case as a scene file: the model's own models (with their transforms and background)
// seen as the case sees them, so that `pipediff diff --scene FILE` draws exactly that case.
#pragma once

#include <string>

#include "sweep/random_view.h"

namespace pipediff {

// The scene file's text for the case, to be written at `scene_path`. Model files inside
// `relative_root` (the sweep's own folder) are named relative to the scene file, so the folder
// can move; every other model by its absolute path.
std::string case_scene_json(const std::string& model_spec, const SweepCase& c,
                            const std::string& scene_path, const std::string& relative_root,
                            const std::string& description);

// The one command that draws the case again and compares it, as a user would type it.
std::string case_diff_command(const SweepCase& c, const std::string& scene_path,
                              const std::string& out);

}  // namespace pipediff
