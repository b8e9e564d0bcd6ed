// The `depth=window-z24` rule's store: window z in [0, 1] as a 24-bit depth buffer holds it,
// converted as llvmpipe converts it, read back as a float in [0, 1].
#pragma once

#include <algorithm>
#include <cmath>

#include "base/always_inline.h"

namespace pipediff {

// A 24-bit depth buffer holds z (2^24 - 1) rounded; ties then go to the first drawn. As llvmpipe
// converts it (lp_bld_conv.c, lp_build_clamped_float_to_unsigned_norm: 24 bits are the float
// mantissa's plus one): the product in float, then rounded to nearest even. The float product is
// itself rounded (to 1/2 or 1/4 step at the depths of most scenes), which decides which of two
// nearly equal depths wins: the edge two triangles share in wireframe.
PIPEDIFF_ALWAYS_INLINE float z24_depth(float window_z) {
  constexpr float steps = 16777215.0f;
  // min(max()) is clamp() to the bit, NaN and -0 included, and a loop over pixels runs it as one
  // vector instruction each.
  const float clamped = std::min(std::max(window_z, 0.0f), 1.0f);
  return float(double(std::nearbyint(clamped * steps)) / double(steps));
}

}  // namespace pipediff
