// The notes' vertex stage (`transform=notes`): each corner to camera space (notes 2.3), a
// triangle with a corner behind the camera culled (3.5) or cut at GL's near plane in camera space,
// then projected to pixels (3.4) with its depth (3.4.1). No GL clip coordinates on this path.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "pipeline/depth_range.h"
#include "pipeline/projection.h"
#include "pipeline/render_request.h"
#include "raster/screen_primitive.h"
#include "scene/camera.h"
#include "shading/surface_shading.h"

namespace pipediff {

// A corner before projection: its camera-space position (notes 2.3) and its attributes.
struct CameraVertex {
  glm::vec3 camera{0.0f};
  Varyings v;
};

CameraVertex lerp(const CameraVertex& a, const CameraVertex& b, float t);

// notes 3.5 under the `near=cull` rule: a triangle with a corner behind the camera is not drawn.
// V has a camera-space position `camera`.
template <class V>
bool culled_behind_camera(NearPlane rule, const std::array<V, 3>& corners) {
  return rule == NearPlane::cull && std::any_of(corners.begin(), corners.end(),
                                                [](const V& c) { return behind_camera(c.camera); });
}

// The `near=clip` rule: the part of the polygon at distance >= `near` (Sutherland and Hodgman
// against one plane, in camera space, where clip coordinates are linear).
std::vector<CameraVertex> clip_near(const std::vector<CameraVertex>& polygon, float near);

class NotesVertexStage {
 public:
  NotesVertexStage(const Scene& scene, const RenderRequest& request);

  // One lit triangle onto `out`: as it is, as the fan left by the near plane, or not at all.
  void triangle(const ShadedTriangle& shaded, std::uint32_t primitive, ScreenPrimitives& out) const;

  // A corner of a line or a point: camera space, then pixels (the caller drops those behind the
  // camera, notes 3.5).
  CameraVertex corner(glm::vec3 world, const Varyings& v) const;
  // Pixel position, depth (as the depth rule says) and the perspective step of one corner.
  RasterVertex to_raster(const CameraVertex& c, const Surface& surface) const;

 private:
  const Camera& camera_;
  const PipelineRules& rules_;
  ImagePlane plane_;
  int height_;
  float near_distance_;  // GL's near plane (depth_range.h), for the `near=clip` rule
  DepthMapping depth_;   // GL's window depth, for the `depth=window-z24` rule
};

}  // namespace pipediff
