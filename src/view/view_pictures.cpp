// The pictures: each panel's texture at the shared zoom, the wipe's split, the pixel grid past
// 8x, each pixel's values in its cell past 40x, and the inspected pixel outlined.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "compare/diff_pictures.h"
#include "view/view_app.h"

namespace pipediff {
namespace {

constexpr float grid_from_zoom = 8.0f;
constexpr float values_from_zoom = 40.0f;

// Black or white, whichever reads on `c`.
ImU32 ink_on(Rgba8 c) {
  const float luma = 0.299f * c.r + 0.587f * c.g + 0.114f * c.b;
  return luma > 140.0f ? IM_COL32(0, 0, 0, 255) : IM_COL32(255, 255, 255, 255);
}

}  // namespace

const Frame* ViewApp::shown_a() const {
  if (explain_step_ > 0 && explain_ && explain_->result) {
    return &explain_->result->steps[explain_step_ - 1].a_frame;
  }
  return frame_ ? &frame_->a : nullptr;
}

void ViewApp::draw_pictures() {
  ImDrawList* draw = ImGui::GetBackgroundDrawList();
  const Rect area = picture_area();
  draw->AddRectFilled({area.x, area.y}, {area.x + area.width, area.y + area.height},
                      IM_COL32(24, 24, 28, 255));
  if (!frame_) {
    draw->AddText({area.x + 20, area.y + 20}, IM_COL32(230, 230, 230, 255),
                  side_error_.empty() ? "drawing the first frame..." : side_error_.c_str());
    return;
  }
  const Frame& a = *shown_a();
  const Frame& b = explain_step_ > 0 ? explain_->result->b_frame : frame_->b;
  if (a.width != width_ || a.height != height_) return;  // a new size is on its way
  draw->PushClipRect({area.x, area.y}, {area.x + area.width, area.y + area.height}, true);
  const float zoom = viewport_.zoom;
  for (const PanelPlace& panel : panels()) {
    const Rect& r = panel.rect;
    const ImVec2 p0{r.x, r.y}, p1{r.x + r.width, r.y + r.height};
    switch (panel.content) {
      case PanelContent::a: draw->AddImage(texture_a_.id(), p0, p1); break;
      case PanelContent::b: draw->AddImage(texture_b_.id(), p0, p1); break;
      case PanelContent::difference: draw->AddImage(texture_difference_.id(), p0, p1); break;
      case PanelContent::causes: draw->AddImage(texture_causes_.id(), p0, p1); break;
      case PanelContent::wipe: {
        // A left of the split, B right of it, the split on a pixel boundary.
        const float split = std::round(wipe_ * float(width_)) / float(width_);
        const float x = r.x + split * r.width;
        draw->AddImage(texture_a_.id(), p0, {x, p1.y}, {0, 0}, {split, 1});
        draw->AddImage(texture_b_.id(), {x, p0.y}, p1, {split, 0}, {1, 1});
        draw->AddLine({x, p0.y}, {x, p1.y}, IM_COL32(255, 255, 255, 220), 2.0f);
        draw->AddCircleFilled({x, (p0.y + p1.y) / 2}, 6.0f, IM_COL32(255, 255, 255, 220));
        break;
      }
    }
    // The visible pixels of this panel.
    const int x0 = std::max(0, int(std::floor((area.x - r.x) / zoom)));
    const int y0 = std::max(0, int(std::floor((area.y - r.y) / zoom)));
    const int x1 = std::min(width_, int(std::ceil((area.x + area.width - r.x) / zoom)));
    const int y1 = std::min(height_, int(std::ceil((area.y + area.height - r.y) / zoom)));
    if (zoom >= grid_from_zoom && x1 > x0 && y1 > y0) {
      const ImU32 line = IM_COL32(0, 0, 0, 90);
      for (int x = x0; x <= x1; ++x) {
        draw->AddLine({r.x + x * zoom, r.y + y0 * zoom}, {r.x + x * zoom, r.y + y1 * zoom}, line);
      }
      for (int y = y0; y <= y1; ++y) {
        draw->AddLine({r.x + x0 * zoom, r.y + y * zoom}, {r.x + x1 * zoom, r.y + y * zoom}, line);
      }
    }
    if (zoom >= values_from_zoom) {
      for (int y = y0; y < y1; ++y) {
        for (int x = x0; x < x1; ++x) {
          const std::size_t i = a.index(x, y);
          char text[48];
          Rgba8 under;
          bool show_b = panel.content == PanelContent::b;
          if (panel.content == PanelContent::wipe) show_b = (x + 0.5f) / float(width_) >= wipe_;
          if (panel.content == PanelContent::difference || panel.content == PanelContent::causes) {
            const Rgba8 ca = a.colour[i], cb = b.colour[i];
            std::snprintf(text, sizeof text, "%d\n%d\n%d", std::abs(ca.r - cb.r),
                          std::abs(ca.g - cb.g), std::abs(ca.b - cb.b));
            under = panel.content == PanelContent::difference ? frame_->error_map.pixels[i]
                                                              : frame_->cause_map.pixels[i];
          } else {
            under = show_b ? b.colour[i] : a.colour[i];
            std::snprintf(text, sizeof text, "%d\n%d\n%d", under.r, under.g, under.b);
          }
          draw->AddText({r.x + x * zoom + 3, r.y + y * zoom + 2}, ink_on(under), text);
        }
      }
    }
    if (inspected_) {
      const float px = r.x + float(inspected_->x) * zoom, py = r.y + float(inspected_->y) * zoom;
      const float pad = zoom >= 4.0f ? 0.0f : 3.0f;
      draw->AddRect({px - pad, py - pad},
                    {px + std::max(zoom, 1.0f) + pad, py + std::max(zoom, 1.0f) + pad},
                    pinned_ ? IM_COL32(255, 80, 200, 255) : IM_COL32(255, 255, 255, 200), 0.0f, 0,
                    pinned_ ? 2.0f : 1.0f);
    }
  }
  draw->PopClipRect();
}

}  // namespace pipediff
