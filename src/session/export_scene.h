// The export (pipediff export): everything another renderer needs to draw the picture that
// cpu-raster draws for a request, as JSON: the image, the rules, the camera with GL's matrices,
// the depth range, the lights and their equation, the materials, each model's OBJ file and
// transform, and the primitive-id convention (docs/pipelines.md, "Drawing the same picture
// elsewhere").
#pragma once

#include <string>

#include "pipeline/render_request.h"
#include "scene/scene.h"

namespace pipediff {

// The export's version: the value of its "format" key.
inline constexpr const char* export_format = "pipediff-export 1";

// The export's JSON text for the scene as `side` would draw it; `scene_name` as given by the user.
std::string export_scene_json(const Scene& scene, const RenderRequest& request,
                              const std::string& scene_name);

}  // namespace pipediff
