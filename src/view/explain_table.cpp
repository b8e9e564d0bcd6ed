#include "view/explain_table.h"

#include <algorithm>
#include <cmath>

namespace pipediff {
namespace {

const ExplainSolo* solo_of(const ExplainResult& result, RuleId rule) {
  for (const ExplainSolo& solo : result.solo) {
    if (solo.rule == rule) return &solo;
  }
  return nullptr;
}

const ExplainShare* share_of(const ExplainResult& result, RuleId rule) {
  for (const ExplainShare& share : result.shares.rules) {
    if (share.rule == rule) return &share;
  }
  return nullptr;
}

std::string signed_figure(double value) { return format_measure(value, true); }

}  // namespace

std::vector<ExplainRow> explain_rows(const ExplainResult& result, Measure measure) {
  std::vector<ExplainRow> rows;
  for (std::size_t k = 0; k < result.steps.size(); ++k) {
    const ExplainStep& step = result.steps[k];
    if (step.skipped) continue;
    ExplainRow row{int(k) + 1, step.setting, step.change_in, std::nullopt, std::nullopt};
    if (const ExplainSolo* solo = solo_of(result, step.rule))
      row.alone = solo->change_in.of(measure);
    if (const ExplainShare* share = share_of(result, step.rule)) row.share = share->of(measure);
    rows.push_back(std::move(row));
  }
  // The size of what a rule does, whichever way it goes: a rule that brings A closer to B
  // (negative) ranks by how much closer.
  auto size = [measure](const ExplainRow& row) {
    return std::fabs(row.share ? *row.share : double(row.change.of(measure)));
  };
  std::stable_sort(rows.begin(), rows.end(),
                   [&](const ExplainRow& x, const ExplainRow& y) { return size(x) > size(y); });
  return rows;
}

ExplainCells explain_headings(Measure measure) {
  return {"#", "rule", "share " + std::string(measure_name(measure)), "pixels", "abs", "max"};
}

ExplainCells explain_cells(const ExplainRow& row) {
  return {std::to_string(row.step),
          row.setting,
          row.share ? signed_figure(*row.share) : "-",
          signed_figure(double(row.change.pixels)),
          signed_figure(double(row.change.abs)),
          signed_figure(double(row.change.max))};
}

ExplainCells comparison_cells(const std::string& which, const std::string& name,
                              const CompareResult& result) {
  const Magnitudes m = magnitudes(result);
  return {which,
          name,
          "",
          format_measure(double(m.pixels), false),
          format_measure(double(m.abs), false),
          format_measure(double(m.max), false)};
}

std::string alone_text(const ExplainRow& row, Measure measure) {
  if (!row.alone) return "alone: not drawn";
  return "alone from the notes' rules: " + signed_figure(double(*row.alone)) + " " +
         std::string(measure_name(measure));
}

std::array<float, explain_column_count> explain_column_widths(const std::vector<ExplainCells>& rows,
                                                              const TextWidth& text,
                                                              const WidgetStyle& style) {
  std::array<float, explain_column_count> widths{};
  for (const ExplainCells& row : rows) {
    for (std::size_t c = 0; c < explain_column_count; ++c) {
      widths[c] = std::max(widths[c], text(row[c]) + 2 * style.cell_padding_x);
    }
  }
  return widths;
}

float explain_table_width(const TextWidth& text, const WidgetStyle& style, long long pixels) {
  // The widest text of each column: headings, the longest setting or comparison name, and the
  // largest figures an image of `pixels` pixels can have (abs: 255 on three channels of each),
  // signed, a share with its fraction.
  const double most_abs = double(3 * 255 * std::max(1LL, pixels));
  std::string longest_name = notes_against_gl;
  for (const RuleDescriptor& rule : rule_descriptors()) {
    const std::string setting = rule.setting(rule.gl_value);
    if (text(setting) > text(longest_name)) longest_name = setting;
  }
  const ExplainCells widest = {"start",
                               longest_name,
                               signed_figure(-most_abs - 0.5),
                               signed_figure(-double(std::max(1LL, pixels))),
                               signed_figure(-most_abs),
                               "-255"};
  float width = 0;
  for (const float column :
       explain_column_widths({explain_headings(Measure::pixels), widest}, text, style)) {
    width += column;
  }
  return width;
}

}  // namespace pipediff
