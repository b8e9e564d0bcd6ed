// `transform=matrix`: the vertex stage in GL's clip coordinates, as llvmpipe's draw module runs it.
#include "raster/llvmpipe/vertex_transform.h"

#include <array>
#include <cmath>
#include <vector>

#include "pipeline/clip_space.h"
#include "pipeline/projection.h"
#include "raster/llvmpipe/clipper.h"
#include "raster/llvmpipe/coverage.h"
#include "raster/vertex_stage.h"

namespace pipediff {
namespace {

ClipVertex lerp(const ClipVertex& a, const ClipVertex& b, float t) {
  return {pipediff::lerp(a.camera, b.camera, t), a.clip + t * (b.clip - a.clip), lerp(a.v, b.v, t)};
}

// A triangle on to llvmpipe's setup, which culls back faces by the snapped area's sign, not the
// float one: a sliver the float area calls a back face can be drawn as a front face.
void emit_to_setup(Faces faces, const std::array<RasterVertex, 3>& corners, int height,
                   const Surface& surface, std::uint32_t primitive, ScreenPrimitives& out) {
  if (faces == Faces::cull_back &&
      !llvmpipe_front_facing(corners[0].window, corners[1].window, corners[2].window, height)) {
    return;
  }
  emit_triangle(Faces::all, corners, surface, primitive, out);
}

}  // namespace

MatrixVertexStage::MatrixVertexStage(const Scene& scene, const RenderRequest& request)
    : camera_(scene.camera),
      rules_(request.rules),
      wireframe_(request.wireframe),
      width_(request.width),
      height_(request.height),
      model_view_projection_(
          model_view_projection(scene, clip_mapping(scene, request.width, request.height))) {}

ClipVertex MatrixVertexStage::corner(glm::vec3 world, const Varyings& v) const {
  // Summed column by column from the left, as GLSL's matrix times vector is compiled (Mesa's
  // NIR, without fused multiply-adds on llvmpipe); glm adds the pairs (0, 1) and (2, 3) first.
  const glm::mat4& m = model_view_projection_;
  // Made whole, each field once: a million triangles' corners are made per frame.
  return {world_to_camera(camera_, world),
          ((m[0] * world.x + m[1] * world.y) + m[2] * world.z) + m[3], v};
}

// GL's way from clip coordinates to the window: divide by w, then the viewport transform
// (x_w = x_ndc W/2 + W/2, y up). The notes' pixel coordinate puts integers at pixel centres
// with y down: x_w - 1/2 and H - y_w - 1/2.
RasterVertex MatrixVertexStage::to_raster(const ClipVertex& c, const Surface& surface) const {
  const float one_over_w = 1.0f / c.clip.w;
  const float half_w = 0.5f * float(width_), half_h = 0.5f * float(height_);
  // One fused multiply-add, as llvmpipe's draw module does it (draw_llvm.c, generate_viewport:
  // lp_build_fmuladd(x * (1 / w), scale, translate)); the same as two steps when W/2 is a
  // power of two. A corner the clipper made gets its window position from draw_pipe_clip.c's
  // interp instead, in C: x * (1 / w) * scale + translate, unfused.
  const float x_window = c.made_by_clipper ? c.clip.x * one_over_w * half_w + half_w
                                           : std::fma(c.clip.x * one_over_w, half_w, half_w);
  const float y_window = c.made_by_clipper ? c.clip.y * one_over_w * half_h + half_h
                                           : std::fma(c.clip.y * one_over_w, half_h, half_h);
  RasterVertex r{{x_window - 0.5f, float(height_) - y_window - 0.5f}, c.v, {x_window, y_window}};
  if (rules_.interpolation == Interpolation::perspective)
    to_perspective_form(r.v, one_over_w, surface);
  // The depth rule: GL's window z (z_ndc / 2 + 1/2), or the notes' 1/|z| (3.4.1).
  r.v.inverse_depth = rules_.depth == DepthRule::window_z24 ? c.clip.z * one_over_w * 0.5f + 0.5f
                                                            : inverse_depth(c.camera);
  return r;
}

void MatrixVertexStage::triangle(const ShadedTriangle& shaded, std::uint32_t primitive,
                                 ScreenPrimitives& out) const {
  const std::array<ClipVertex, 3> corners = {corner(shaded.positions[0], shaded.corners[0]),
                                             corner(shaded.positions[1], shaded.corners[1]),
                                             corner(shaded.positions[2], shaded.corners[2])};
  if (culled_behind_camera(rules_.near_plane, corners)) return;  // notes 3.5
  const Surface& surface = shaded.surface;

  // As llvmpipe: a triangle with a corner outside the clip volume goes through the draw
  // module's clipper (clipper.h), its fan drawn with llvmpipe's planes, one primitive for the
  // whole fan. GL's near plane is one of the clipper's; under near=cull (the notes' rule) it is
  // left out, so that only triangles behind the camera are dropped.
  unsigned clipmask = 0;
  for (const ClipVertex& c : corners) clipmask |= llvmpipe_clipmask(c.clip);
  if (rules_.near_plane != NearPlane::clip) clipmask &= ~llvmpipe_near_plane_bit;
  if (clipmask == 0) {
    emit_to_setup(rules_.faces,
                  {to_raster(corners[0], surface), to_raster(corners[1], surface),
                   to_raster(corners[2], surface)},
                  height_, surface, primitive, out);
    return;
  }
  auto interp = [](const ClipVertex& from, const ClipVertex& to, float t) {
    ClipVertex made = lerp(from, to, t);  // from + t (to - from), as interp's LINTERP
    made.made_by_clipper = true;
    return made;
  };
  if (wireframe_) {
    // glPolygonMode(GL_LINE): the draw module culls the whole triangle first, then clips it;
    // its unfilled stage (draw_pipe_unfilled.c) draws the polygon's flagged edges in order,
    // each as a line, so that the parts of the triangle's edges inside are drawn and the
    // edges along the clip planes are not.
    if (culled(rules_.faces, {to_raster(corners[0], surface), to_raster(corners[1], surface),
                              to_raster(corners[2], surface)})) {
      return;
    }
    const auto polygon = llvmpipe_clip_triangle_with_edges(corners, clipmask, interp);
    std::vector<RasterVertex> raster;
    for (const auto& corner : polygon) raster.push_back(to_raster(corner.v, surface));
    for (std::size_t k = 0; k < polygon.size(); ++k) {
      if (polygon[k].draws_edge()) {
        emit_line(raster[k], raster[(k + 1) % raster.size()], surface, primitive, out);
      }
    }
    return;
  }
  const std::vector<ClipVertex> polygon = llvmpipe_clip_triangle(corners, clipmask, interp);
  std::vector<RasterVertex> raster;
  for (const ClipVertex& c : polygon) raster.push_back(to_raster(c, surface));
  // The draw module's cull stage takes each triangle of the fan by its float area, then
  // llvmpipe's setup by its snapped one.
  for (std::size_t k = 0; k + 2 < raster.size(); ++k) {
    const std::array<RasterVertex, 3> fan = llvmpipe_fan_triangle(raster, k);
    if (!culled(rules_.faces, fan))
      emit_to_setup(rules_.faces, fan, height_, surface, primitive, out);
  }
}

}  // namespace pipediff
