// The draw module's clipper as clipper.h copies it: what it keeps, the fan, and the
// rule that cuts an edge two triangles share at the same point whichever way each walks it.
#include "raster/llvmpipe/clipper.h"

#include <gtest/gtest.h>

#include <glm/vec4.hpp>

using namespace pipediff;

namespace {

struct Corner {
  glm::vec4 clip;
};

Corner interp(const Corner& out, const Corner& in, float t) {
  return {out.clip + t * (in.clip - out.clip)};
}

std::vector<Corner> clip(const std::array<Corner, 3>& triangle) {
  unsigned mask = 0;
  for (const Corner& c : triangle) mask |= llvmpipe_clipmask(c.clip);
  return llvmpipe_clip_triangle(triangle, mask, interp);
}

}  // namespace

TEST(LlvmpipeClipper, ClipMaskBitsFollowDrawLlvm) {
  EXPECT_EQ(llvmpipe_clipmask({0.0f, 0.0f, 0.0f, 1.0f}), 0u);
  EXPECT_EQ(llvmpipe_clipmask({2.0f, 0.0f, 0.0f, 1.0f}), 1u << 0);
  EXPECT_EQ(llvmpipe_clipmask({-2.0f, 0.0f, 0.0f, 1.0f}), 1u << 1);
  EXPECT_EQ(llvmpipe_clipmask({0.0f, 2.0f, 0.0f, 1.0f}), 1u << 2);
  EXPECT_EQ(llvmpipe_clipmask({0.0f, -2.0f, 0.0f, 1.0f}), 1u << 3);
  EXPECT_EQ(llvmpipe_clipmask({0.0f, 0.0f, -2.0f, 1.0f}), llvmpipe_near_plane_bit);
  EXPECT_EQ(llvmpipe_clipmask({0.0f, 0.0f, 2.0f, 1.0f}), 1u << 5);
  EXPECT_EQ(llvmpipe_clipmask({1.0f, -1.0f, 1.0f, 1.0f}), 0u);  // on the planes is inside
}

TEST(LlvmpipeClipper, OneCornerOutsideGivesAQuadFannedFromItsFirstCorner) {
  const std::array<Corner, 3> triangle = {
      {{{0.0f, 0.0f, 0.0f, 1.0f}}, {{3.0f, 0.0f, 0.0f, 1.0f}}, {{0.0f, 0.5f, 0.0f, 1.0f}}}};
  const std::vector<Corner> polygon = clip(triangle);
  ASSERT_EQ(polygon.size(), 4u);
  // The inside corners keep their places; the new ones sit on x = w, in walking order.
  EXPECT_EQ(polygon[0].clip, triangle[0].clip);
  EXPECT_EQ(polygon[1].clip.x, 1.0f);
  EXPECT_EQ(polygon[1].clip.y, 0.0f);
  EXPECT_EQ(polygon[2].clip.x, 1.0f);
  EXPECT_EQ(polygon[3].clip, triangle[2].clip);
  // GL's last provoking vertex: (v[i-1], v[i], v[0]).
  const auto second = llvmpipe_fan_triangle(polygon, 1);
  EXPECT_EQ(second[0].clip, polygon[2].clip);
  EXPECT_EQ(second[1].clip, polygon[3].clip);
  EXPECT_EQ(second[2].clip, polygon[0].clip);
}

TEST(LlvmpipeClipper, ASharedEdgeIsCutAtTheSamePointEitherWay) {
  // Two triangles on the edge a-b (b beyond x = w), walking it in opposite directions, with
  // floats that round: each makes one corner on a-b, and the two must be the same bits.
  const Corner a{{0.3f, 0.1f, 0.2f, 0.7f}}, b{{2.9f, 0.35f, -0.4f, 1.3f}};
  const Corner c{{0.1f, 0.6f, 0.1f, 0.9f}}, d{{0.2f, -0.5f, 0.3f, 1.1f}};
  const std::vector<Corner> first = clip({a, b, c});   // a, ab, bc, c
  const std::vector<Corner> second = clip({b, a, d});  // ba, a, d, db
  ASSERT_EQ(first.size(), 4u);
  ASSERT_EQ(second.size(), 4u);
  EXPECT_EQ(first[1].clip, second[0].clip);
  // Both start from a, the end nearer the plane.
  const float da = llvmpipe_clip_distance(a.clip, 0), db = llvmpipe_clip_distance(b.clip, 0);
  EXPECT_EQ(first[1].clip, interp(a, b, da / (da - db)).clip);
}

TEST(LlvmpipeClipper, ATriangleOutsideOnePlaneOrWithNaNIsDropped) {
  EXPECT_TRUE(
      clip({{{{2.0f, 0.0f, 0.0f, 1.0f}}, {{3.0f, 0.0f, 0.0f, 1.0f}}, {{2.0f, 0.5f, 0.0f, 1.0f}}}})
          .empty());
  const float nan = std::nanf("");
  EXPECT_TRUE(
      clip({{{{2.0f, 0.0f, 0.0f, 1.0f}}, {{nan, 0.0f, 0.0f, 1.0f}}, {{0.0f, 0.5f, 0.0f, 1.0f}}}})
          .empty());
}
