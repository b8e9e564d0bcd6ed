// Writing diff's folder: the pictures, the composite with its labels and figures, the reports.
#include "session/diff_folder.h"

#include <cstdio>

#include "base/output_file.h"
#include "compare/diff_pictures.h"
#include "compare/report.h"

namespace pipediff {
namespace {

SideInfo side_info(const DiffSide& s) {
  return {std::string(s.side.pipeline->pipeline), s.options.context,
          describe_rules(s.side.request.rules), s.frame.device, s.side.kept_rules};
}

std::string figures_text(const CompareResult& r) {
  char line[512];
  std::string text;
  std::snprintf(line, sizeof line, "max_abs %d   mean_abs %.4f   rmse %.4f   psnr %s   %s\n",
                r.max_abs_overall, r.mean_abs, r.rmse,
                r.psnr ? std::to_string(*r.psnr).substr(0, 6).c_str() : "inf (identical)",
                r.pass ? "PASS" : "FAIL");
  text += line;
  std::snprintf(line, sizeof line, "pixels differing %zu (%.3f%%)", r.pixels_differing,
                100.0 * double(r.pixels_differing) / double(std::max(1, r.width * r.height)));
  text += line;
  if (r.causes) {
    std::snprintf(line, sizeof line, ":  coverage %zu   visibility %zu   shading %zu",
                  r.causes->coverage, r.causes->visibility, r.causes->shading);
    text += line;
  }
  return text;
}

}  // namespace

std::string panel_label(const char* letter, const RenderOptions& options, const Frame& frame) {
  std::string label = std::string(letter) + ": " + options.pipeline + ", rules " + options.rules;
  if (!frame.device.renderer.empty()) {
    label += "\n" + options.context + ", " +
             frame.device.renderer.substr(0, frame.device.renderer.find(' '));
  }
  return label;
}

void write_diff_folder(OutputFolder& out, const DiffSide& a, const DiffSide& b,
                       const CompareResult& result, const ComparePolicy& policy,
                       const std::string& scene_name) {
  write_diff_folder(out, {a.frame, panel_label("A", a.options, a.frame), side_info(a)},
                    {b.frame, panel_label("B", b.options, b.frame), side_info(b)}, result, policy,
                    scene_name);
}

void write_diff_folder(OutputFolder& out, const FolderSide& a, const FolderSide& b,
                       const CompareResult& result, const ComparePolicy& policy,
                       const std::string& scene_name) {
  const Image image_a = a.frame.image(), image_b = b.frame.image();
  const Image heatmap = error_heatmap(result);
  save_png(out.file("a.png"), image_a);
  save_png(out.file("b.png"), image_b);
  save_png(out.file("heatmap.png"), heatmap);
  save_png(out.file("mask.png"), cause_mask(result));
  save_png(out.file("composite.png"),
           composite({{&image_a, a.label},
                      {&image_b, b.label},
                      {&heatmap,
                       "difference (log scale), max " + std::to_string(result.max_abs_overall)}},
                     figures_text(result)));
  write_file_atomically(out.file("report.json"),
                        diff_report_json(result, policy, a.info, b.info, scene_name) + "\n");
  write_file_atomically(out.file("report.html"), diff_report_html(result, policy, a.info, b.info,
                                                                  scene_name, out.staging()));
}

}  // namespace pipediff
