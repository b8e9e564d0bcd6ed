// cpu-raster: the notes' rasteriser (sections 2, 3 and 5). Each triangle is taken to camera
// space (2.3), culled if a vertex is behind the camera (3.5), projected (3.4), optionally back-
// face culled, shaded flat, Gouraud (5.5) or Phong (5.6), and filled by rakes (3.3) or stroked
// by lines (3.2), keeping the nearest by 1/|z| (3.4.1).
#pragma once

#include <cstddef>

#include "pipeline/frame.h"
#include "pipeline/render_request.h"
#include "scene/scene.h"

namespace pipediff {

// Which rule values cpu-raster follows (indices into rule_table()).
bool cpu_raster_supports(std::size_t rule, int value);

// Frame depth is 1/|z| (0 where nothing was drawn).
Frame render_cpu_raster(const Scene& scene, const RenderRequest& request);

}  // namespace pipediff
