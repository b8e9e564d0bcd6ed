// The words the window writes on and beside its pictures, and the widths that let its drop-downs
// read whole, worked out without a window so that the model tests hold them: the panels' titles,
// the side blink shows, each pipeline's depth in its own units, and the controls' widths from the
// width of their longest label (a student once met drop-downs one letter wide).
#pragma once

#include <functional>
#include <span>
#include <string>
#include <string_view>

#include "pipeline/rules.h"

namespace pipediff {

inline constexpr const char* side_letters[] = {"A", "B"};

// "A: cpu-raster, notes": the side, its pipeline and the rules asked for (a --rules text, its
// commas spaced so that a title can wrap between rules).
std::string side_title(int side, std::string_view pipeline, std::string_view rules);
// "difference: the notes against GL": what A against B compares (comparison_name, rules.h).
std::string difference_title(const std::string& a_rules, const std::string& b_rules);
// "cause mask: the notes against GL".
std::string mask_title(const std::string& a_rules, const std::string& b_rules);
// "showing A: cpu-raster, notes": the side blink shows now.
std::string blink_title(int side, std::string_view pipeline, std::string_view rules);

// A pixel's depth as its pipeline stored it, labelled in that pipeline's units: the notes'
// "1/|z| = 0.271" (depth=inverse-z, larger is nearer) or GL's "window z = 0.8123 (24-bit:
// 13628131)" (depth=window-z24: the float GL reads back is the integer over 2^24 - 1); a pixel
// no primitive covered holds the cleared value, and says so.
std::string depth_units(DepthRule rule);  // "1/|z|", "window z"
std::string depth_text(DepthRule rule, float depth, bool covered);

// ---- Widths, in window pixels.

// How wide a text is drawn in the window's font (ImGui::CalcTextSize's x).
using TextWidth = std::function<float(std::string_view)>;

// The sizes of Dear ImGui's style that a drop-down's and a table's widths add to their text.
struct WidgetStyle {
  float frame_padding_x = 4;   // inside a frame, each side of its text
  float frame_height = 19;     // a frame's height: the width of a drop-down's arrow button
  float cell_padding_x = 4;    // inside a table cell, each side
  float window_padding_x = 8;  // inside a window, each side
  float scrollbar = 14;        // a window's vertical scroll bar
};

// The width of a drop-down that shows the longest of `labels` whole: the text, the frame's
// padding on both sides and the arrow button.
float combo_width(std::span<const std::string_view> labels, const TextWidth& text,
                  const WidgetStyle& style);

// The controls' widths, from the labels they show.
struct ControlWidths {
  float rule_value_combo = 0;  // every rule's A and B drop-downs: its longest value label fits
  float rule_name = 0;         // the rules table's first column: the longest rule name
  float rules_table = 0;       // the rules table: name, A and B with their cells' padding
  float pipeline_combo = 0;    // the A and B pipeline drop-downs
  float explain_table = 0;     // the Explain tab's table at its widest (explain_table.h)
  float side_panel = 0;        // the side panel, which holds the widest of them
};

// `pipelines`: every pipeline's name; `pixels`: the picture's, which bound explain's figures. The
// side panel is at least `min_side_panel` wide.
ControlWidths control_widths(std::span<const std::string_view> pipelines, const TextWidth& text,
                             const WidgetStyle& style, float min_side_panel, long long pixels);

}  // namespace pipediff
