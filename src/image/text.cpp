// stb_easy_font builds each glyph from axis-aligned quads; filling them is all we need.
#include "image/text.h"

#include <algorithm>
#include <vector>

#include <stb_easy_font.h>

namespace pipediff {

void fill_rect(Image& image, int x0, int y0, int x1, int y1, Rgba8 colour) {
  x0 = std::max(x0, 0);
  y0 = std::max(y0, 0);
  x1 = std::min(x1, image.width);
  y1 = std::min(y1, image.height);
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) image.at(x, y) = colour;
}

void draw_text(Image& image, int x, int y, const std::string& text, Rgba8 colour, int scale) {
  struct Vertex {
    float x, y, z;
    unsigned char rgba[4];
  };
  std::vector<Vertex> quads(text.size() * 70 + 16);  // stb's estimate: ~270 bytes a character
  std::string copy = text;
  const int count = stb_easy_font_print(0, 0, copy.data(), nullptr, quads.data(),
                                        int(quads.size() * sizeof(Vertex)));
  for (int q = 0; q < count; ++q) {
    const Vertex& a = quads[q * 4];
    const Vertex& c = quads[q * 4 + 2];
    fill_rect(image, x + int(a.x * scale), y + int(a.y * scale), x + int(c.x * scale),
              y + int(c.y * scale), colour);
  }
}

int text_width(const std::string& text, int scale) {
  std::string copy = text;
  return stb_easy_font_width(copy.data()) * scale;
}

int text_height(const std::string& text, int scale) {
  std::string copy = text;
  return stb_easy_font_height(copy.data()) * scale;
}

}  // namespace pipediff
