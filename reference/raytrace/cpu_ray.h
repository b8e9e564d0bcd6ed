// cpu-ray: the notes' ray caster (section 4) as a pipeline. Through each pixel centre goes a ray
// from the centre of projection (notes 3.4 run backwards), the nearest hit is found in a BVH
// (bvh.h), and the hit is shaded exactly as cpu-raster shades a pixel (surface_shading.h).
// Frame depth is 1/|z| (0 where nothing was hit), as under cpu-raster's notes depth rule.
#pragma once

#include <memory>

#include "pipeline/renderer.h"

namespace pipediff {

// GL's coverage (a ray per pixel centre), the notes' depth and transform, every other rule;
// every shading mode and shadows; no wireframe.
const PipelineCapabilities& cpu_ray_capabilities();

// Keeps its BVH across renders of one scene (rebuilt when the near rule drops other triangles).
// Draws on `threads` threads (registry.h: renderer_threads).
std::unique_ptr<Renderer> make_cpu_ray_renderer(int threads);

}  // namespace pipediff
