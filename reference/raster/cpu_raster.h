// cpu-raster: the notes' rasteriser (sections 2, 3 and 5). Each triangle is taken to camera
// space (2.3), culled if a vertex is behind the camera (3.5), projected (3.4), optionally back-
// face culled, shaded flat, Gouraud (5.5) or Phong (5.6), and filled by rakes (3.3) or stroked
// by lines (3.2), keeping the nearest by 1/|z| (3.4.1). Where the rules ask for GL's way, it
// computes it as Mesa's llvmpipe does (llvmpipe/).
#pragma once

#include <memory>

#include "pipeline/renderer.h"

namespace pipediff {

// Every rule value, every shading mode, wireframe; no shadows.
const PipelineCapabilities& cpu_raster_capabilities();

// Frame depth is 1/|z| under the notes' depth rule (0 where nothing was drawn), window z under
// GL's.
// Draws on `threads` threads (registry.h: renderer_threads).
// `keep_primitives`: the vertex stage's output stays allocated for the next frame to fill (a
// warm frame of a million triangles faults no fresh pages in); false for a caller that draws
// one frame.
std::unique_ptr<Renderer> make_cpu_raster_renderer(int threads, bool keep_primitives = true);

}  // namespace pipediff
