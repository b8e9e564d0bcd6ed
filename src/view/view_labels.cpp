#include "view/view_labels.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "view/explain_table.h"

namespace pipediff {
namespace {

// "notes,coverage=pixel-centre" as "notes, coverage=pixel-centre": a title wraps at its spaces.
std::string spaced_commas(std::string_view rules) {
  std::string out;
  for (std::size_t i = 0; i < rules.size(); ++i) {
    out += rules[i];
    if (rules[i] == ',' && i + 1 < rules.size() && rules[i + 1] != ' ') out += ' ';
  }
  return out;
}

float widest(std::span<const std::string_view> labels, const TextWidth& text) {
  float width = 0;
  for (const std::string_view label : labels) width = std::max(width, text(label));
  return width;
}

}  // namespace

std::string side_title(int side, std::string_view pipeline, std::string_view rules) {
  return std::string(side_letters[side]) + ": " + std::string(pipeline) + ", " +
         spaced_commas(rules);
}

std::string difference_title(const std::string& a_rules, const std::string& b_rules) {
  return "difference: " + spaced_commas(comparison_name(a_rules, b_rules));
}

std::string mask_title(const std::string& a_rules, const std::string& b_rules) {
  return "cause mask: " + spaced_commas(comparison_name(a_rules, b_rules));
}

std::string blink_title(int side, std::string_view pipeline, std::string_view rules) {
  return "showing " + side_title(side, pipeline, rules);
}

std::string depth_units(DepthRule rule) {
  return rule == DepthRule::window_z24 ? "window z" : "1/|z|";
}

std::string depth_text(DepthRule rule, float depth, bool covered) {
  char text[96];
  if (!covered) {
    std::snprintf(text, sizeof text, "%s = %.4g (cleared: no primitive)", depth_units(rule).c_str(),
                  depth);
  } else if (rule == DepthRule::window_z24) {
    // GL reads its 24-bit depth back as the integer over 2^24 - 1 (notes 3.4.1's OpenGL part).
    constexpr double steps = 16777215.0;
    std::snprintf(text, sizeof text, "window z = %.4f (24-bit: %lld)", depth,
                  (long long)std::llround(double(depth) * steps));
  } else {
    std::snprintf(text, sizeof text, "1/|z| = %.4g", depth);
  }
  return text;
}

float combo_width(std::span<const std::string_view> labels, const TextWidth& text,
                  const WidgetStyle& style) {
  return widest(labels, text) + 2 * style.frame_padding_x + style.frame_height;
}

ControlWidths control_widths(std::span<const std::string_view> pipelines, const TextWidth& text,
                             const WidgetStyle& style, float min_side_panel, long long pixels) {
  ControlWidths w;
  for (const RuleDescriptor& rule : rule_descriptors()) {
    w.rule_value_combo = std::max(w.rule_value_combo, combo_width(rule.values(), text, style));
    w.rule_name = std::max(w.rule_name, text(rule.name));
  }
  const float cells = 3 * 2 * style.cell_padding_x;
  w.rules_table = w.rule_name + 2 * w.rule_value_combo + cells;
  w.pipeline_combo = combo_width(pipelines, text, style);
  w.explain_table = explain_table_width(text, style, pixels);
  const float content = std::max({w.rules_table, w.explain_table});
  w.side_panel = std::max(min_side_panel, content + 2 * style.window_padding_x + style.scrollbar);
  return w;
}

}  // namespace pipediff
