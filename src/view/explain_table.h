// The Explain tab's table, without a window: explain's rules ranked as `pipediff explain` ranks
// them (the largest share of the chosen measure first, abs by default), each with its share and
// its step's change in all three measures, between the baseline, "the notes against GL", and the
// final comparison. The cells are the texts the window shows, so that the columns' widths are
// worked out from them (view_labels.h).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "session/explain.h"
#include "session/measure.h"
#include "view/view_labels.h"

namespace pipediff {

// One rule A drew at its step.
struct ExplainRow {
  int step = 0;                    // its place among explain's steps, from 1 (`step N` shows it)
  std::string setting;             // "near=clip": the rule at GL's value
  Magnitudes change;               // what its step changed, on top of the steps before it
  std::optional<long long> alone;  // under the measure: the rule alone from the notes' rules
  std::optional<double> share;     // under the measure: its order-free share (Shapley value)
};

// The steps A drew, largest share under `measure` first (by the step's change where explain
// worked out no shares), explain's order among equals.
std::vector<ExplainRow> explain_rows(const ExplainResult& result, Measure measure);

inline constexpr std::size_t explain_column_count = 6;
using ExplainCells = std::array<std::string, explain_column_count>;
// "#", "rule", "share abs", "pixels", "abs", "max".
ExplainCells explain_headings(Measure measure);
// A rule's row: its step, setting, share under the measure, and its step's change in pixels,
// abs and max, signed.
ExplainCells explain_cells(const ExplainRow& row);
// The start ("start", "the notes against GL") or the final comparison ("final", "gl"): its
// figures as they are.
ExplainCells comparison_cells(const std::string& which, const std::string& name,
                              const CompareResult& result);
// The rule alone, for a row's tooltip: "alone from the notes' rules: -1,234 abs".
std::string alone_text(const ExplainRow& row, Measure measure);

// Each column as wide as the longest of `rows`' texts and its heading, cell padding included.
std::array<float, explain_column_count> explain_column_widths(const std::vector<ExplainCells>& rows,
                                                              const TextWidth& text,
                                                              const WidgetStyle& style);
// The table at its widest: every column as wide as the longest text it can hold (the longest
// rule setting, the baseline's name, figures of an image of up to `pixels` pixels).
float explain_table_width(const TextWidth& text, const WidgetStyle& style, long long pixels);

}  // namespace pipediff
