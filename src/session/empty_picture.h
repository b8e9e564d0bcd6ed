// A render that covers no pixel is most often a mistake in the view, not in a pipeline: the camera
// looks away from the model, every face is culled, the model lies behind the near plane. Said as
// a warning, with the numbers, by every command that draws (render_side).
#pragma once

#include <string>

#include "pipeline/frame.h"
#include "pipeline/render_request.h"
#include "scene/scene.h"

namespace pipediff {

// Whether the frame covers no pixel: every id is the background's. A frame without ids (an
// outside renderer's) is never empty.
bool covers_nothing(const Frame& frame);

// The likeliest reason the scene drawn with this request covers no pixel, with its numbers:
// "every vertex is behind the camera: the camera at (0, 0, 3) looks along (0, 0, -1), the model's
// centre (0, 0, 5) is 2 behind it; point camera.look_at at the model".
std::string why_nothing_is_covered(const Scene& scene, const RenderRequest& request);

}  // namespace pipediff
