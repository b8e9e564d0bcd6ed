// Where the window draws its pictures: A | B | difference side by side, or one of them alone,
// at one zoom and offset shared by every panel, so that a pixel sits at the same place in each.
#pragma once

#include <optional>
#include <vector>

#include <glm/vec2.hpp>

namespace pipediff {

enum class ViewMode { side_by_side, a, b, difference, causes, blink, wipe };
inline constexpr const char* view_mode_names[] = {"side", "a",     "b",   "diff",
                                                  "mask", "blink", "wipe"};

// What one panel shows.
enum class PanelContent { a, b, difference, causes, wipe };

struct Rect {
  float x = 0, y = 0, width = 0, height = 0;
  bool contains(glm::vec2 p) const {
    return p.x >= x && p.y >= y && p.x < x + width && p.y < y + height;
  }
};

// The zoom (window pixels per image pixel) and the offset of the first panel's top-left from
// the picture area's, in window pixels.
struct ImageViewport {
  float zoom = 1.0f;
  glm::vec2 offset{0.0f};
};

struct PanelPlace {
  PanelContent content;
  Rect rect;  // the whole image, zoomed, in window pixels (it may reach outside the area)
};

inline constexpr float panel_gap = 8.0f;

// The panels of `mode`. Blink shows A, or B while `blink_shows_b`.
std::vector<PanelPlace> layout_panels(ViewMode mode, const Rect& area, const ImageViewport& view,
                                      int image_width, int image_height, bool blink_shows_b);

// The image pixel under window point `p`, in whichever panel holds it.
std::optional<glm::ivec2> pixel_at(const std::vector<PanelPlace>& panels, glm::vec2 p, float zoom);

// The window point at the centre of pixel (x, y) of the first panel.
glm::vec2 window_point_of(const std::vector<PanelPlace>& panels, glm::ivec2 pixel, float zoom);

// The viewport that shows the panels whole in `area`: zoom 1 (every pixel one screen pixel)
// when they fit, else the largest zoom that fits; centred.
ImageViewport fit_viewport(ViewMode mode, const Rect& area, int image_width, int image_height);

// Zooms by `factor` keeping the image point under window point `p` where it is, in whichever
// of the panels (side by side, `image_width` wide each) `p` lies.
void zoom_about(ImageViewport& view, float factor, glm::vec2 p, const Rect& area, int image_width);

}  // namespace pipediff
