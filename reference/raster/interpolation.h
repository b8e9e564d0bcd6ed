// notes 3.1: interpolation I(x, y, s) from x to y in s steps,
//   v_i = x + (i - 1) (y - x) / (s - 1),  i = 1 .. s,
// one step at a time, as the lines (3.2) and rakes (3.3) take it. The notes ask for s >= 2; for
// s = 1 the single value is x. Works for any T with lerp(T, T, float): floats, glm vectors, a
// vertex's attributes.
#pragma once

#include "shading/lerp.h"

namespace pipediff {

// The fraction (i - 1) / (s - 1) of the way from x to y at step i (1-based).
inline float interpolation_fraction(long long s, long long i) {
  return s > 1 ? float(double(i - 1) / double(s - 1)) : 0.0f;
}

// v_i of I(x, y, s).
template <class T>
T interpolation_step(const T& x, const T& y, long long s, long long i) {
  return lerp(x, y, interpolation_fraction(s, i));
}

}  // namespace pipediff
