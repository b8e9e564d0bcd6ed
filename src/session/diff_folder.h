// The outputs of `pipediff diff` in one folder: a.png, b.png, heatmap.png, mask.png,
// composite.png, report.json and report.html. The command line and the window's "save" write
// them with this one function. The five pictures are made and encoded on as many threads as
// the machine has cores (at most five): at 4K their PNGs were most of diff's time.
#pragma once

#include <string>

#include "base/output_folder.h"
#include "compare/compare.h"
#include "compare/report.h"
#include "session/phase_clock.h"
#include "session/render_options.h"

namespace pipediff {

// One side as the command line named it, as it was prepared, and what it drew.
struct DiffSide {
  const RenderOptions& options;
  const PreparedSide& side;
  const Frame& frame;
};

// Writes every file into `out`'s staging folder; the caller commits. Each file is a phase of
// `clock`, when there is one.
// `judged`: the composite's figures say PASS or FAIL under `policy`; lesson, whose two sides differ
// on purpose, leaves the verdict out.
void write_diff_folder(OutputFolder& out, const DiffSide& a, const DiffSide& b,
                       const CompareResult& result, const ComparePolicy& policy,
                       const std::string& scene_name, PhaseClock* clock = nullptr,
                       bool judged = true);

// A pipeline's panel label in the composite: "A: gl-shader, rules gl" and, for GL, the context
// and the renderer's first word.
std::string panel_label(const char* letter, const RenderOptions& options, const Frame& frame);

// Any side, a pipeline's or not (a golden image, an outside renderer): its frame, the label of
// its panel in the composite, and what the reports say drew it.
struct FolderSide {
  const Frame& frame;
  std::string label;
  SideInfo info;
};
void write_diff_folder(OutputFolder& out, const FolderSide& a, const FolderSide& b,
                       const CompareResult& result, const ComparePolicy& policy,
                       const std::string& scene_name, PhaseClock* clock = nullptr,
                       bool judged = true);

}  // namespace pipediff
