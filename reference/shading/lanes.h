// Eight floats worked on lane by lane, as llvmpipe's fragment shader runs one shader on eight
// pixels at once. The lighting equation (lighting.cpp) is written once, over a `Real` that is
// float for one point or Lanes for eight: each operation here is a loop over the lanes that the
// compiler makes one SIMD instruction (eight floats under AVX2), and each lane gets the IEEE result
// its float would, bit for bit (the same operations in the same order; -ffp-contract=off fuses
// none). With the float overloads below, the equation reads the same over either.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <type_traits>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "base/always_inline.h"

namespace pipediff {

struct Lanes {
  static constexpr int count = 8;
  float lane[count];

  Lanes() = default;                          // uninitialised, as a float is
  PIPEDIFF_ALWAYS_INLINE Lanes(float same) {  // NOLINT: a float stands for eight of itself
    for (int k = 0; k < count; ++k) lane[k] = same;
  }
  PIPEDIFF_ALWAYS_INLINE float& operator[](int k) { return lane[k]; }
  PIPEDIFF_ALWAYS_INLINE float operator[](int k) const { return lane[k]; }
};

// A comparison's answer in each lane, 0 or 1 (a 32-bit lane, as wide as a float's, so that
// selecting by it vectorises).
struct LaneMask {
  std::int32_t lane[Lanes::count];
};

// f(k) for each lane k: the one loop every operation below is.
template <class F>
PIPEDIFF_ALWAYS_INLINE Lanes each_lane(F&& f) {
  Lanes r;
  for (int k = 0; k < Lanes::count; ++k) r[k] = f(k);
  return r;
}
template <class F>
PIPEDIFF_ALWAYS_INLINE LaneMask each_lane_test(F&& f) {
  LaneMask r;
  for (int k = 0; k < Lanes::count; ++k) r.lane[k] = f(k) ? 1 : 0;
  return r;
}

#define PIPEDIFF_LANES_OPERATOR(op)                                                      \
  PIPEDIFF_ALWAYS_INLINE Lanes operator op(const Lanes& a, const Lanes& b) {             \
    return each_lane([&](int k) PIPEDIFF_ALWAYS_INLINE_LAMBDA { return a[k] op b[k]; }); \
  }
PIPEDIFF_LANES_OPERATOR(+)
PIPEDIFF_LANES_OPERATOR(-)
PIPEDIFF_LANES_OPERATOR(*)
PIPEDIFF_LANES_OPERATOR(/)
#undef PIPEDIFF_LANES_OPERATOR

PIPEDIFF_ALWAYS_INLINE Lanes operator-(const Lanes& a) {
  return each_lane([&](int k) PIPEDIFF_ALWAYS_INLINE_LAMBDA { return -a[k]; });
}
PIPEDIFF_ALWAYS_INLINE LaneMask operator>(const Lanes& a, const Lanes& b) {
  return each_lane_test([&](int k) PIPEDIFF_ALWAYS_INLINE_LAMBDA { return a[k] > b[k]; });
}
// ---- What the equation asks of its Real, for float and for Lanes alike.

PIPEDIFF_ALWAYS_INLINE bool any(bool m) { return m; }
PIPEDIFF_ALWAYS_INLINE bool any(const LaneMask& m) {
  std::int32_t any = 0;
  for (int k = 0; k < Lanes::count; ++k) any |= m.lane[k];
  return any != 0;
}

// m ? a : b.
PIPEDIFF_ALWAYS_INLINE float select(bool m, float a, float b) { return m ? a : b; }
PIPEDIFF_ALWAYS_INLINE Lanes select(const LaneMask& m, const Lanes& a, const Lanes& b) {
  return each_lane([&](int k) PIPEDIFF_ALWAYS_INLINE_LAMBDA { return m.lane[k] ? a[k] : b[k]; });
}

// std::max's (a < b) ? b : a, as glm::max has it too.
PIPEDIFF_ALWAYS_INLINE float max_of(float a, float b) { return std::max(a, b); }
PIPEDIFF_ALWAYS_INLINE Lanes max_of(const Lanes& a, const Lanes& b) {
  return each_lane([&](int k) PIPEDIFF_ALWAYS_INLINE_LAMBDA { return std::max(a[k], b[k]); });
}

PIPEDIFF_ALWAYS_INLINE Lanes sqrt(const Lanes& a) {
  return each_lane([&](int k) PIPEDIFF_ALWAYS_INLINE_LAMBDA { return std::sqrt(a[k]); });
}

// a^n where `a > 0`, else 0: libm's powf in each lane (it has no SIMD form that gives its bits).
PIPEDIFF_ALWAYS_INLINE float power_where_positive(float a, float n) {
  return a > 0.0f ? std::pow(a, n) : 0.0f;
}
inline Lanes power_where_positive(const Lanes& a, float n) {
  Lanes r;
  for (int k = 0; k < Lanes::count; ++k) r[k] = power_where_positive(a[k], n);
  return r;
}

// ---- Vectors of Lanes: eight glm::vec3, by component, with glm's operations in glm's order.

struct LaneVec3 {
  Lanes x, y, z;
  LaneVec3() = default;
  PIPEDIFF_ALWAYS_INLINE LaneVec3(Lanes x, Lanes y, Lanes z) : x(x), y(y), z(z) {}
  PIPEDIFF_ALWAYS_INLINE explicit LaneVec3(float same) : x(same), y(same), z(same) {}
  PIPEDIFF_ALWAYS_INLINE LaneVec3(const glm::vec3& v) : x(v.x), y(v.y), z(v.z) {}  // NOLINT

  PIPEDIFF_ALWAYS_INLINE glm::vec3 at(int k) const { return {x[k], y[k], z[k]}; }
  PIPEDIFF_ALWAYS_INLINE void set(int k, const glm::vec3& v) {
    x[k] = v.x;
    y[k] = v.y;
    z[k] = v.z;
  }
  PIPEDIFF_ALWAYS_INLINE LaneVec3& operator+=(const LaneVec3& b) {
    x = x + b.x;
    y = y + b.y;
    z = z + b.z;
    return *this;
  }
};

PIPEDIFF_ALWAYS_INLINE LaneVec3 operator+(const LaneVec3& a, const LaneVec3& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
PIPEDIFF_ALWAYS_INLINE LaneVec3 operator-(const LaneVec3& a, const LaneVec3& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
PIPEDIFF_ALWAYS_INLINE LaneVec3 operator-(const LaneVec3& a) { return {-a.x, -a.y, -a.z}; }
PIPEDIFF_ALWAYS_INLINE LaneVec3 operator*(const LaneVec3& a, const Lanes& s) {
  return {a.x * s, a.y * s, a.z * s};
}
PIPEDIFF_ALWAYS_INLINE LaneVec3 operator*(const Lanes& s, const LaneVec3& a) {
  return {s * a.x, s * a.y, s * a.z};
}
PIPEDIFF_ALWAYS_INLINE LaneVec3 operator/(const LaneVec3& a, const Lanes& s) {
  return {a.x / s, a.y / s, a.z / s};
}
// glm::dot: (x*x' + y*y') + z*z'.
PIPEDIFF_ALWAYS_INLINE Lanes dot(const LaneVec3& a, const LaneVec3& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
// glm::length: sqrt(dot(v, v)).
PIPEDIFF_ALWAYS_INLINE Lanes length(const LaneVec3& v) { return sqrt(dot(v, v)); }
// glm::normalize: v * (1 / sqrt(dot(v, v))).
PIPEDIFF_ALWAYS_INLINE LaneVec3 normalize(const LaneVec3& v) {
  return v * (Lanes(1.0f) / sqrt(dot(v, v)));
}
// glm::max, each component.
PIPEDIFF_ALWAYS_INLINE LaneVec3 max_of(const LaneVec3& a, const LaneVec3& b) {
  return {max_of(a.x, b.x), max_of(a.y, b.y), max_of(a.z, b.z)};
}
PIPEDIFF_ALWAYS_INLINE glm::vec3 max_of(const glm::vec3& a, const glm::vec3& b) {
  return glm::max(a, b);
}
PIPEDIFF_ALWAYS_INLINE LaneVec3 select(const LaneMask& m, const LaneVec3& a, const LaneVec3& b) {
  return {select(m, a.x, b.x), select(m, a.y, b.y), select(m, a.z, b.z)};
}

// The vector of a Real: glm::vec3 over float, LaneVec3 over Lanes.
template <class Real>
using Vec3Of = std::conditional_t<std::is_same_v<Real, float>, glm::vec3, LaneVec3>;

}  // namespace pipediff
