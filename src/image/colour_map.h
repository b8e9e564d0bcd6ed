// A perceptually ordered colour map for error images: viridis (van der Walt and Smith, the
// default of matplotlib), dark blue for 0 to yellow for 1, lightness rising throughout.
#pragma once

#include "image/colour.h"

namespace pipediff {

// t in [0, 1], clamped.
Rgba8 viridis(float t);

}  // namespace pipediff
