// The clipper of Mesa 22.3's draw module, which llvmpipe runs every triangle with a corner outside
// the clip volume through, reproduced operation for operation so that the polygon it leaves, the
// corners it makes and the fan it draws are llvmpipe's, bit for bit.
//
// What Mesa does (src/gallium/auxiliary/draw):
//  - draw_llvm.c, generate_clipmask: each vertex gets a bit per plane it is strictly outside of:
//    bit 0 x > w, bit 1 x + w < 0, bit 2 y > w, bit 3 y + w < 0, bit 4 z + w < 0 (near),
//    bit 5 z > w (far). A triangle whose three masks are all zero is drawn as it is; one with a
//    plane all three are outside of is dropped (draw_pipe_clip.c, clip_tri); the rest go to
//    do_clip_tri, which clips against the planes of the three masks ORed, lowest bit first.
//  - llvmpipe asks for no guard band while a depth buffer is bound (lp_context.c:
//    draw_set_driver_clipping(draw, false, false, false, true); lp_state_derived.c turns the guard
//    band on only for its linear path, which needs no depth buffer): x and y are clipped too.
//  - draw_context.c: the planes are (-1,0,0,1), (1,0,0,1), (0,-1,0,1), (0,1,0,1), (0,0,1,1),
//    (0,0,-1,1); getclipdist is dot4(clip position, plane), summed left to right in float.
//  - do_clip_tri, per plane (Sutherland and Hodgman): a vertex with distance >= 0 stays; where the
//    sign changes between the previous vertex and this one, a new vertex is made. Its t is taken
//    from the end nearer to the plane, and interpolation starts from that end: leaving the inside
//    (dp < 0), t = dp / (dp - dp_prev) from the outside vertex when -dp < dp_prev, otherwise
//    t = -dp_prev / (dp - dp_prev) from the inside one; coming back in the same with the roles
//    swapped. So an edge two triangles share is cut at the same point, bit for bit, whichever way
//    each walks it (no cracks). A NaN or infinite distance drops the triangle.
//  - interp: every attribute, the clip position included, is out + t (in - out) in float
//    (LINTERP), `out` the end it starts from; then the new vertex's window position is
//    pos * (1 / w) * scale + translate in C, unfused (draw_llvm.c's viewport for the original
//    vertices fuses it: the caller tells them apart).
//  - Edge flags (for glPolygonMode(GL_LINE), drawn after the clipper by draw_pipe_unfilled.c):
//    see ClippedCorner. emit_poly's fan sets the header flags so that the unfilled stage draws the
//    polygon's flagged edges in order, each from corner k to corner k + 1.
//  - emit_poly: the polygon is drawn as a fan around its first vertex; with GL's last provoking
//    vertex the triangles are (v[i-1], v[i], v[0]), i = 2 .. n-1, v[0] provoking (its flat
//    attributes copied from the original provoking vertex).
#pragma once

#include <array>
#include <cmath>
#include <vector>

#include <glm/vec4.hpp>

namespace pipediff {

inline constexpr unsigned llvmpipe_near_plane_bit = 1u << 4;

// draw_llvm.c's clip mask of one vertex (all six planes).
inline unsigned llvmpipe_clipmask(glm::vec4 q) {
  unsigned mask = 0;
  if (q.x > q.w) mask |= 1u << 0;
  if (q.x + q.w < 0.0f) mask |= 1u << 1;
  if (q.y > q.w) mask |= 1u << 2;
  if (q.y + q.w < 0.0f) mask |= 1u << 3;
  if (q.z + q.w < 0.0f) mask |= 1u << 4;
  if (q.z > q.w) mask |= 1u << 5;
  return mask;
}

// getclipdist for the six view-volume planes: dot4(position, plane), in Mesa's order of sums.
inline float llvmpipe_clip_distance(glm::vec4 q, int plane) {
  static constexpr float planes[6][4] = {{-1, 0, 0, 1}, {1, 0, 0, 1}, {0, -1, 0, 1},
                                         {0, 1, 0, 1},  {0, 0, 1, 1}, {0, 0, -1, 1}};
  const float* p = planes[plane];
  return q.x * p[0] + q.y * p[1] + q.z * p[2] + q.w * p[3];
}

// A corner of the clipped polygon with its two edge flags (do_clip_tri's inEdges, and the
// vertex's edgeflag), which say whether draw_pipe_unfilled.c draws the edge from this corner to the
// next: only where both are set. A corner made where the polygon leaves a frustum plane has its
// vertex flag cleared, so that the edge along the plane is not drawn; one made where it comes back
// in copies the flag of the corner outside; every other flag follows the edge it lies on.
template <class V>
struct ClippedCorner {
  V v;
  bool edge = true;
  bool vertex_edgeflag = true;
  bool draws_edge() const { return edge && vertex_edgeflag; }
};

// do_clip_tri on the triangle (v0, v1, v2) against the planes in `clipmask`: the polygon left,
// with its edge flags, empty when nothing is. V has a glm::vec4 `clip`; interp(out, in, t) makes
// the vertex at out + t (in - out), every attribute.
template <class V, class Interp>
std::vector<ClippedCorner<V>> llvmpipe_clip_triangle_with_edges(const std::array<V, 3>& triangle,
                                                                unsigned clipmask,
                                                                Interp&& interp) {
  std::vector<ClippedCorner<V>> in, out;
  for (const V& v : triangle) in.push_back({v});
  for (int plane = 0; plane < 6 && in.size() >= 3; ++plane) {
    if (!(clipmask & (1u << plane))) continue;
    out.clear();
    const std::size_t n = in.size();
    float dp_prev = llvmpipe_clip_distance(in[0].v.clip, plane);
    if (!std::isfinite(dp_prev)) return {};
    for (std::size_t i = 1; i <= n; ++i) {
      const ClippedCorner<V>& prev = in[i - 1];
      const ClippedCorner<V>& vert = in[i % n];  // the first again at the end: no rotation
      const float dp = llvmpipe_clip_distance(vert.v.clip, plane);
      if (!std::isfinite(dp)) return {};
      bool different_sign;
      if (dp_prev >= 0.0f) {
        out.push_back(prev);
        different_sign = dp < 0.0f;
      } else {
        different_sign = !(dp < 0.0f);
      }
      if (different_sign) {
        const float denom = dp - dp_prev;
        if (dp < 0.0f) {  // going out: no edge along the frustum plane
          out.push_back({-dp < dp_prev ? interp(vert.v, prev.v, dp / denom)
                                       : interp(prev.v, vert.v, -dp_prev / denom),
                         prev.edge, false});
        } else {  // coming back in
          out.push_back({-dp_prev < dp ? interp(prev.v, vert.v, -dp_prev / denom)
                                       : interp(vert.v, prev.v, dp / denom),
                         prev.edge, prev.vertex_edgeflag});
        }
      }
      dp_prev = dp;
    }
    std::swap(in, out);
  }
  if (in.size() < 3) return {};
  return in;
}

// The polygon alone, for filled triangles.
template <class V, class Interp>
std::vector<V> llvmpipe_clip_triangle(const std::array<V, 3>& triangle, unsigned clipmask,
                                      Interp&& interp) {
  std::vector<V> polygon;
  for (const auto& corner : llvmpipe_clip_triangle_with_edges(triangle, clipmask, interp)) {
    polygon.push_back(corner.v);
  }
  return polygon;
}

// emit_poly's fan with GL's last provoking vertex: triangle k (k = 0 .. n-3) of an n-gon.
template <class V>
std::array<V, 3> llvmpipe_fan_triangle(const std::vector<V>& polygon, std::size_t k) {
  return {polygon[k + 1], polygon[k + 2], polygon[0]};
}

}  // namespace pipediff
