// cpu-ray: the notes' ray caster (section 4) as a pipeline. Through each pixel centre goes a ray
// from the centre of projection (notes 3.4 run backwards), the nearest hit is found in a BVH
// (bvh.h), and the hit is shaded exactly as cpu-raster shades a pixel (surface_shading.h).
// Frame depth is 1/|z| (0 where nothing was hit), as under cpu-raster's notes depth rule.
#pragma once

#include <cstddef>

#include "pipeline/frame.h"
#include "pipeline/render_request.h"
#include "scene/scene.h"

namespace pipediff {

// Which rule values cpu-ray follows (indices into rule_table()).
bool cpu_ray_supports(std::size_t rule, int value);

// Throws InputError for what a ray caster does not draw (wireframe).
Frame render_cpu_ray(const Scene& scene, const RenderRequest& request);

}  // namespace pipediff
