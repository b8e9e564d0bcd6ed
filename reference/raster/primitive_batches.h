// The vertex stage over a whole scene, on several threads: the scene's triangles cut into runs,
// each run lit and taken to pixels (NotesVertexStage or MatrixVertexStage, as the `transform` rule
// says) into a batch of its own, and binned by tile there. Batches in order hold every primitive
// in scene order, the order the depth test sees, whichever thread made them.
#pragma once

#include <vector>

#include "pipeline/render_request.h"
#include "raster/screen_primitive.h"
#include "raster/tiles.h"
#include "scene/scene.h"
#include "shading/lighting.h"
#include "shading/surface_shading.h"

namespace pipediff {

struct PrimitiveBatch {
  ScreenPrimitives primitives;
  TileBins bins;  // empty when no grid was given
};

// Each instance's mesh in world space, with normals, as the vertex stage reads it: made once per
// loaded scene (instances and meshes stay as they were loaded, renderer.h), as a GL pipeline
// uploads its vertices once.
std::vector<WorldMesh> world_meshes(const Scene& scene, int threads);

// Primitive ids: every instance's triangles in scene order first, then every instance's OBJ
// lines and points. `worlds`: world_meshes(scene). `eye`: GL's eye coordinates, where `lighting`
// lights the meshes, or null to light them in world space (shade_triangle).
// `grid`: the tiles to bin into, or null for no
// bins (a pixel's trace). Into `batches`, whose storage the last frame's left: a persistent
// renderer passes the same vector every frame, so that a frame of a million triangles (300 bytes
// each) writes into memory it already has instead of faulting fresh pages in.
void run_vertex_stage(const Scene& scene, const std::vector<WorldMesh>& worlds, const EyeSpace* eye,
                      const RenderRequest& request, const LightingModel& lighting, int threads,
                      const TileGrid* grid, std::vector<PrimitiveBatch>& batches);

}  // namespace pipediff
