// A scene file for the view a window shows: the scene's own models (by absolute path, with
// their transforms), its lights, ambient level and background, and the window's camera, size
// and shading, so that `pipediff diff --scene FILE` draws exactly that view.
#pragma once

#include <string>

#include "pipeline/render_request.h"
#include "scene/scene.h"

namespace pipediff {

// `scene_spec` is what --scene named (a built-in name, a .json or an .obj); `scene` is what it
// loaded, with the camera to write.
std::string scene_json_for_view(const std::string& scene_spec, const Scene& scene,
                                const RenderRequest& request);

}  // namespace pipediff
