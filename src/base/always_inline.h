// PIPEDIFF_ALWAYS_INLINE: for the few small functions the rasterisers call at every pixel, inlined
// into the pixel loop whatever the compiler's size heuristics decide (Mesa's ALWAYS_INLINE), so
// that a pixel's attributes stay in registers instead of travelling through copies and calls.
#pragma once

#define PIPEDIFF_ALWAYS_INLINE inline __attribute__((always_inline))
// The same for a lambda: [&](int x) PIPEDIFF_ALWAYS_INLINE_LAMBDA { ... }.
#define PIPEDIFF_ALWAYS_INLINE_LAMBDA __attribute__((always_inline))
