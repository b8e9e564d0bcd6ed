// Text drawn into an Image without system fonts: stb_easy_font's quads, scaled and filled.
// Coordinates in pixels from the image's top left.
#pragma once

#include <string>

#include "image/image.h"

namespace pipediff {

// Draws `text` (ASCII, '\n' for new lines) with its top left at (x, y), each font unit
// `scale` pixels. Clipped to the image.
void draw_text(Image& image, int x, int y, const std::string& text, Rgba8 colour, int scale = 2);

// The size `text` takes at `scale`.
int text_width(const std::string& text, int scale = 2);
int text_height(const std::string& text, int scale = 2);

// Fills the rectangle [x0, x1) x [y0, y1), clipped to the image.
void fill_rect(Image& image, int x0, int y0, int x1, int y1, Rgba8 colour);

}  // namespace pipediff
