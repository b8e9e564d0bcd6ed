// GL's vertex stage as llvmpipe computes it (`transform=matrix`): clip coordinates by one matrix,
// summed as Mesa's NIR sums them; triangles with a corner outside the clip volume through the draw
// module's clipper (clipper.h); the viewport fused as draw_llvm.c fuses it, unfused where the
// clipper made the corner. Window coordinates are GL's: y up, pixel centres at halves.
#pragma once

#include <cstdint>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "pipeline/render_request.h"
#include "raster/screen_primitive.h"
#include "scene/camera.h"
#include "shading/surface_shading.h"

namespace pipediff {

// A corner before the viewport: its camera-space position (notes 2.3, for the notes' depth and
// near=cull rules), its clip coordinates and its attributes.
struct ClipVertex {
  glm::vec3 camera{0.0f};
  glm::vec4 clip{0.0f};
  Varyings v;
  bool made_by_clipper = false;  // a corner llvmpipe's clipper made (clipper.h)
};

class MatrixVertexStage {
 public:
  MatrixVertexStage(const Scene& scene, const RenderRequest& request);

  // One lit triangle onto `out`: as it is, as the clipper's fan (or, in wireframe, its edges),
  // or not at all.
  void triangle(const ShadedTriangle& shaded, std::uint32_t primitive, ScreenPrimitives& out) const;

  // A corner of a line or a point: camera space and clip coordinates, then the window (the
  // caller drops those behind the camera, notes 3.5).
  ClipVertex corner(glm::vec3 world, const Varyings& v) const;
  // Divide by w and the viewport: pixel and window position, depth, perspective step (the
  // attributes into perspective-correct form as the surface's shading has them).
  RasterVertex to_raster(const ClipVertex& c, const Surface& surface) const;

 private:
  const Camera& camera_;
  const PipelineRules& rules_;
  bool wireframe_;
  int width_, height_;
  glm::mat4 model_view_projection_;  // world to clip space
};

}  // namespace pipediff
