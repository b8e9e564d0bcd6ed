// The pictures: each panel's texture at the shared zoom with its title above it (side, pipeline,
// rules; the comparison's name) and its key below (the difference's log scale, the mask's
// causes), the wipe's split with its sides labelled, the side blink shows, the pixel grid past
// 8x, each pixel's values in its cell past 40x, the inspected pixel outlined, and what predict
// mode hides until the reveal.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "compare/diff_pictures.h"
#include "image/colour_map.h"
#include "view/view_app.h"

namespace pipediff {
namespace {

constexpr float grid_from_zoom = 8.0f;
constexpr float values_from_zoom = 40.0f;

constexpr ImU32 text_ink = IM_COL32(230, 230, 230, 255);
constexpr ImU32 dim_ink = IM_COL32(170, 170, 175, 255);
constexpr ImU32 label_back = IM_COL32(20, 20, 24, 210);

// Black or white, whichever reads on `c`.
ImU32 ink_on(Rgba8 c) {
  const float luma = 0.299f * c.r + 0.587f * c.g + 0.114f * c.b;
  return luma > 140.0f ? IM_COL32(0, 0, 0, 255) : IM_COL32(255, 255, 255, 255);
}

ImU32 im_colour(Rgba8 c) { return IM_COL32(c.r, c.g, c.b, 255); }

// Text on a dark box, so that it reads over any picture; returns the box's width.
float label(ImDrawList* draw, ImVec2 at, const std::string& text) {
  const ImVec2 size = ImGui::CalcTextSize(text.c_str());
  draw->AddRectFilled({at.x - 3, at.y - 1}, {at.x + size.x + 3, at.y + size.y + 1}, label_back);
  draw->AddText(at, text_ink, text.c_str());
  return size.x + 6;
}

// The difference's key, as error_heatmap draws it under the heatmap: viridis from 0 to the
// largest error on the log scale, ticks at 1, 10 and 100 where they fit, the ends labelled.
void draw_heat_key(ImDrawList* draw, const Rect& panel, int top) {
  const float x0 = panel.x, x1 = panel.x + std::max(120.0f, std::min(panel.width, 360.0f));
  const float y = panel.y + panel.height + 4, bar = 8;
  const int steps = 64;
  for (int k = 0; k < steps; ++k) {
    const float a = x0 + (x1 - x0) * float(k) / steps, b = x0 + (x1 - x0) * float(k + 1) / steps;
    draw->AddRectFilled({a, y}, {b + 0.5f, y + bar}, im_colour(viridis(float(k) / (steps - 1))));
  }
  const std::string high = std::to_string(top);
  const float high_x = x1 - ImGui::CalcTextSize(high.c_str()).x;
  draw->AddText({x0, y + bar + 1}, text_ink, "0");
  draw->AddText({high_x, y + bar + 1}, text_ink, high.c_str());
  for (const int tick : {1, 10, 100}) {
    const float x = x0 + heat(tick, top) * (x1 - x0);
    const std::string text = std::to_string(tick);
    const float half = ImGui::CalcTextSize(text.c_str()).x / 2;
    if (tick >= top || x + half + 6 > high_x || x - half < x0 + 10) continue;
    draw->AddLine({x, y}, {x, y + bar}, text_ink);
    draw->AddText({x - half, y + bar + 1}, text_ink, text.c_str());
  }
  draw->AddText({x0, y + bar + 15}, dim_ink, "largest channel difference, log scale");
}

// The mask's key: each cause's colour and how many pixels it has.
void draw_cause_key(ImDrawList* draw, const Rect& panel, const CompareResult& r) {
  float x = panel.x, y = panel.y + panel.height + 4;
  const float right = panel.x + std::max(panel.width, 240.0f);
  for (const Cause cause : {Cause::coverage, Cause::visibility, Cause::shading}) {
    const std::size_t count = !r.causes                    ? 0
                              : cause == Cause::coverage   ? r.causes->coverage
                              : cause == Cause::visibility ? r.causes->visibility
                                                           : r.causes->shading;
    const std::string text = std::string(cause_name(cause)) + " " + std::to_string(count);
    const float width = 14 + ImGui::CalcTextSize(text.c_str()).x + 12;
    if (x + width > right && x > panel.x) {  // the next line
      x = panel.x;
      y += 16;
    }
    draw->AddRectFilled({x, y + 2}, {x + 10, y + 12}, im_colour(cause_colour(cause)));
    draw->AddText({x + 14, y}, text_ink, text.c_str());
    x += width;
  }
}

// Where predict mode hides a picture: a card over the panel.
void draw_hidden(ImDrawList* draw, const Rect& r) {
  draw->AddRectFilled({r.x, r.y}, {r.x + r.width, r.y + r.height}, IM_COL32(44, 44, 52, 255));
  const char* text = "hidden until you reveal (Predict tab)";
  const float wrap = std::max(60.0f, r.width - 16);
  draw->AddText(ImGui::GetFont(), ImGui::GetFontSize(), {r.x + 8, r.y + r.height / 2 - 8}, dim_ink,
                text, nullptr, wrap);
}

}  // namespace

std::string ViewApp::panel_title(PanelContent content, const ShownView& view) const {
  switch (content) {
    case PanelContent::a:
    case PanelContent::b: {
      const int s = content == PanelContent::a ? 0 : 1;
      const std::string& rules = s == 0 ? view.a_asked : view.b_asked;
      // A preset goes only as far as a pipeline follows it: the live title says so.
      const bool partly = explain_step_ == 0 && !sides_[s].kept.empty();
      const std::string where = partly ? " (where it can)" : "";
      if (mode_ == ViewMode::blink) return blink_title(s, sides_[s].pipeline, rules) + where;
      return side_title(s, sides_[s].pipeline, rules) + where;
    }
    case PanelContent::difference: return difference_title(view.a_asked, view.b_asked);
    case PanelContent::causes: return mask_title(view.a_asked, view.b_asked);
    case PanelContent::wipe:
      return "wipe: A left of the line (" + sides_[0].pipeline + ", " + view.a_asked +
             "), B right of it (" + sides_[1].pipeline + ", " + view.b_asked + ")";
  }
  return {};
}

// The title above the panel, wrapped to its width; it stays in the window when the panel is
// moved up out of it.
void ViewApp::draw_titles(const PanelPlace& panel, const ShownView& view) {
  ImDrawList* draw = ImGui::GetBackgroundDrawList();
  const std::string title = panel_title(panel.content, view);
  const float wrap = std::max(panel.rect.width, 160.0f);
  const ImVec2 size = ImGui::CalcTextSize(title.c_str(), nullptr, false, wrap);
  const float y = std::max(2.0f, panel.rect.y - size.y - 4);
  draw->AddText(ImGui::GetFont(), ImGui::GetFontSize(), {panel.rect.x, y}, text_ink, title.c_str(),
                nullptr, wrap);
}

void ViewApp::draw_key(const PanelPlace& panel, const ShownView& view) {
  ImDrawList* draw = ImGui::GetBackgroundDrawList();
  if (b_hidden()) return;
  if (panel.content == PanelContent::difference) {
    draw_heat_key(draw, panel.rect, view.figures->max_abs_overall);
  } else if (panel.content == PanelContent::causes) {
    draw_cause_key(draw, panel.rect, *view.figures);
  }
}

void ViewApp::draw_pictures() {
  ImDrawList* draw = ImGui::GetBackgroundDrawList();
  const Rect area = picture_area();
  const ImVec2 whole0{area.x, 0}, whole1{area.x + area.width, area.y + area.height + key_band};
  draw->AddRectFilled(whole0, whole1, IM_COL32(24, 24, 28, 255));
  const ShownView view = shown();
  if (!view.a) {
    draw->AddText({area.x + 20, area.y + 20}, text_ink,
                  side_error_.empty() ? "drawing the first frame..." : side_error_.c_str());
    return;
  }
  if (view.a->width != width_ || view.a->height != height_) return;  // a new size is on its way
  for (const PanelPlace& panel : panels()) {
    draw->PushClipRect({area.x, area.y}, {area.x + area.width, area.y + area.height}, true);
    draw_panel(panel, view);
    draw->PopClipRect();
    // Titles and keys in the bands above and below the pictures, inside the picture side.
    draw->PushClipRect(whole0, whole1, true);
    draw_titles(panel, view);
    draw_key(panel, view);
    draw->PopClipRect();
  }
}

void ViewApp::draw_panel(const PanelPlace& panel, const ShownView& view) {
  ImDrawList* draw = ImGui::GetBackgroundDrawList();
  const Rect& r = panel.rect;
  const ImVec2 p0{r.x, r.y}, p1{r.x + r.width, r.y + r.height};
  const bool hidden = b_hidden() && panel.content != PanelContent::a;
  switch (panel.content) {
    case PanelContent::a: draw->AddImage(texture_a_.id(), p0, p1); break;
    case PanelContent::b: draw->AddImage(texture_b_.id(), p0, p1); break;
    case PanelContent::difference: draw->AddImage(texture_difference_.id(), p0, p1); break;
    case PanelContent::causes: draw->AddImage(texture_causes_.id(), p0, p1); break;
    case PanelContent::wipe: draw_wipe(r); break;
  }
  if (hidden) {
    draw_hidden(draw, r);
  } else {
    draw_cells(panel, view);
  }
  if (inspected_) {
    const float zoom = viewport_.zoom;
    const float px = r.x + float(inspected_->x) * zoom, py = r.y + float(inspected_->y) * zoom;
    const float pad = zoom >= 4.0f ? 0.0f : 3.0f;
    draw->AddRect({px - pad, py - pad},
                  {px + std::max(zoom, 1.0f) + pad, py + std::max(zoom, 1.0f) + pad},
                  pinned_ ? IM_COL32(255, 80, 200, 255) : IM_COL32(255, 255, 255, 200), 0.0f, 0,
                  pinned_ ? 2.0f : 1.0f);
  }
}

// A left of the split, B right of it, the split on a pixel boundary, each side labelled at the
// line (predict mode hides B's side).
void ViewApp::draw_wipe(const Rect& r) {
  ImDrawList* draw = ImGui::GetBackgroundDrawList();
  const ImVec2 p0{r.x, r.y}, p1{r.x + r.width, r.y + r.height};
  const float split = std::round(wipe_ * float(width_)) / float(width_);
  const float x = r.x + split * r.width;
  draw->AddImage(texture_a_.id(), p0, {x, p1.y}, {0, 0}, {split, 1});
  if (b_hidden()) {
    draw_hidden(draw, {x, r.y, p1.x - x, r.height});
  } else {
    draw->AddImage(texture_b_.id(), {x, p0.y}, p1, {split, 0}, {1, 1});
  }
  draw->AddLine({x, p0.y}, {x, p1.y}, IM_COL32(255, 255, 255, 220), 2.0f);
  draw->AddCircleFilled({x, (p0.y + p1.y) / 2}, 6.0f, IM_COL32(255, 255, 255, 220));
  const float top = std::max(r.y, picture_area().y) + 6;
  const std::string left = "< A: " + sides_[0].pipeline, right = "B: " + sides_[1].pipeline + " >";
  label(draw, {x - 8 - ImGui::CalcTextSize(left.c_str()).x, top}, left);
  label(draw, {x + 8, top}, right);
}

// The pixel grid past 8x and each pixel's values past 40x, over the visible part of the panel.
void ViewApp::draw_cells(const PanelPlace& panel, const ShownView& view) {
  ImDrawList* draw = ImGui::GetBackgroundDrawList();
  const Rect area = picture_area();
  const Rect& r = panel.rect;
  const float zoom = viewport_.zoom;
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
  if (zoom < values_from_zoom) return;
  const Frame& a = *view.a;
  const Frame& b = *view.b;
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      const std::size_t i = a.index(x, y);
      char text[48];
      Rgba8 under;
      bool show_b = panel.content == PanelContent::b;
      if (panel.content == PanelContent::wipe) show_b = (x + 0.5f) / float(width_) >= wipe_;
      if (show_b && b_hidden()) continue;
      if (panel.content == PanelContent::difference || panel.content == PanelContent::causes) {
        const Rgba8 ca = a.colour[i], cb = b.colour[i];
        std::snprintf(text, sizeof text, "%d\n%d\n%d", std::abs(ca.r - cb.r), std::abs(ca.g - cb.g),
                      std::abs(ca.b - cb.b));
        const Cause cause =
            view.figures->cause_map.empty() ? Cause::none : view.figures->cause_map[i];
        under = panel.content == PanelContent::difference
                    ? viridis(heat(view.figures->error[i], view.figures->max_abs_overall))
                    : cause_colour(cause);
      } else {
        under = show_b ? b.colour[i] : a.colour[i];
        std::snprintf(text, sizeof text, "%d\n%d\n%d", under.r, under.g, under.b);
      }
      draw->AddText({r.x + x * zoom + 3, r.y + y * zoom + 2}, ink_on(under), text);
    }
  }
}

}  // namespace pipediff
