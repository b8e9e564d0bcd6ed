// Panel placement and the window-to-pixel mapping.
#include "view/panel_layout.h"

#include <algorithm>
#include <cmath>

namespace pipediff {
namespace {

int panel_count(ViewMode mode) { return mode == ViewMode::side_by_side ? 3 : 1; }

}  // namespace

std::vector<PanelPlace> layout_panels(ViewMode mode, const Rect& area, const ImageViewport& view,
                                      int image_width, int image_height, bool blink_shows_b) {
  const float w = float(image_width) * view.zoom, h = float(image_height) * view.zoom;
  // Whole window pixels, so that at zoom 1 each image pixel is exactly one screen pixel.
  const float x0 = std::floor(area.x + view.offset.x), y0 = std::floor(area.y + view.offset.y);
  auto at = [&](int k, PanelContent content) {
    return PanelPlace{content, {x0 + float(k) * (w + panel_gap), y0, w, h}};
  };
  switch (mode) {
    case ViewMode::side_by_side:
      return {at(0, PanelContent::a), at(1, PanelContent::b), at(2, PanelContent::difference)};
    case ViewMode::a: return {at(0, PanelContent::a)};
    case ViewMode::b: return {at(0, PanelContent::b)};
    case ViewMode::difference: return {at(0, PanelContent::difference)};
    case ViewMode::causes: return {at(0, PanelContent::causes)};
    case ViewMode::blink: return {at(0, blink_shows_b ? PanelContent::b : PanelContent::a)};
    case ViewMode::wipe: return {at(0, PanelContent::wipe)};
  }
  return {};
}

std::optional<glm::ivec2> pixel_at(const std::vector<PanelPlace>& panels, glm::vec2 p, float zoom) {
  for (const PanelPlace& panel : panels) {
    if (!panel.rect.contains(p)) continue;
    return glm::ivec2(int(std::floor((p.x - panel.rect.x) / zoom)),
                      int(std::floor((p.y - panel.rect.y) / zoom)));
  }
  return std::nullopt;
}

glm::vec2 window_point_of(const std::vector<PanelPlace>& panels, glm::ivec2 pixel, float zoom) {
  const Rect& r = panels.front().rect;
  return {r.x + (float(pixel.x) + 0.5f) * zoom, r.y + (float(pixel.y) + 0.5f) * zoom};
}

ImageViewport fit_viewport(ViewMode mode, const Rect& area, int image_width, int image_height) {
  const int n = panel_count(mode);
  const float need_w = float(n * image_width) + float(n - 1) * panel_gap;
  const float zoom =
      std::min({1.0f, (area.width - float(n - 1) * panel_gap) / float(n * image_width),
                area.height / float(image_height)});
  const float w = zoom == 1.0f ? need_w : float(n * image_width) * zoom + float(n - 1) * panel_gap;
  ImageViewport view;
  view.zoom = std::max(zoom, 1e-3f);
  view.offset = {std::max(0.0f, std::floor((area.width - w) / 2)),
                 std::max(0.0f, std::floor((area.height - float(image_height) * view.zoom) / 2))};
  return view;
}

void zoom_about(ImageViewport& view, float factor, glm::vec2 p, const Rect& area, int image_width) {
  const float zoom = std::clamp(view.zoom * factor, 1.0f / 64.0f, 256.0f);
  // The panel p is over (or the nearest to its left), and the image point under p in it.
  const float stride = float(image_width) * view.zoom + panel_gap;
  const float x0 = area.x + view.offset.x;
  const float k = std::clamp(std::floor((p.x - x0) / stride), 0.0f, 2.0f);
  const glm::vec2 origin{x0 + k * stride, area.y + view.offset.y};
  const glm::vec2 image_point = (p - origin) / view.zoom;
  // The same image point of the same panel under p at the new zoom.
  const float new_stride = float(image_width) * zoom + panel_gap;
  view.offset =
      p - image_point * zoom - glm::vec2(k * new_stride, 0.0f) - glm::vec2(area.x, area.y);
  view.zoom = zoom;
}

}  // namespace pipediff
