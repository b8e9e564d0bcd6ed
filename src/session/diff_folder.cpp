// Writing diff's folder: the pictures, the composite with its labels and figures, the reports.
#include "session/diff_folder.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <exception>
#include <functional>
#include <system_error>
#include <thread>
#include <vector>

#include "base/output_file.h"
#include "compare/diff_pictures.h"
#include "compare/report.h"

namespace pipediff {
namespace {

SideInfo side_info(const DiffSide& s) {
  return {std::string(s.side.pipeline->pipeline),
          s.options.context,
          describe_rules(s.side.request.rules),
          s.frame.device,
          s.side.kept_rules,
          rule_settings(s.side.request.rules),
          s.options.rules};
}

std::string figures_text(const CompareResult& r, bool judged) {
  char line[512];
  std::string text;
  std::snprintf(line, sizeof line, "max_abs %d   mean_abs %.4f   rmse %.4f   psnr %s   %s\n",
                r.max_abs_overall, r.mean_abs, r.rmse,
                r.psnr ? std::to_string(*r.psnr).substr(0, 6).c_str() : "inf (identical)",
                judged ? (r.pass ? "PASS" : "FAIL") : "");
  text += line;
  std::snprintf(line, sizeof line, "pixels differing %zu (%.3f%%)", r.pixels_differing,
                100.0 * double(r.pixels_differing) / double(std::max(1, r.width * r.height)));
  text += line;
  if (r.causes) {
    std::snprintf(line, sizeof line, ":  coverage %zu   visibility %zu   shading %zu",
                  r.causes->coverage, r.causes->visibility, r.causes->shading);
    text += line;
    text +=
        "\ncoverage: one side drew nothing there   visibility: another primitive won the depth "
        "test   shading: the same primitive, another colour";
  }
  return text;
}

// One picture of the folder: its file and how its pixels are had (a view of pixels that exist,
// or made on the writer's thread).
struct Picture {
  const char* name;
  std::function<ImageView(Image& made)> pixels;
  double ms = 0;  // making, encoding and writing it
  std::exception_ptr error{};
};

// Makes and saves every picture, on up to one thread per core; the first error is rethrown once
// all are done. Each thread takes the next picture in order: the largest (the composite) first.
void save_pictures(const OutputFolder& out, std::vector<Picture>& pictures) {
  std::atomic<std::size_t> next = 0;
  auto work = [&] {
    for (std::size_t i; (i = next++) < pictures.size();) {
      Picture& picture = pictures[i];
      const auto started = std::chrono::steady_clock::now();
      try {
        Image made;
        save_png(out, picture.name, picture.pixels(made));
      } catch (...) {
        picture.error = std::current_exception();
      }
      picture.ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started)
              .count();
    }
  };
  const std::size_t threads =
      std::clamp<std::size_t>(std::thread::hardware_concurrency(), 1, pictures.size());
  std::vector<std::thread> helpers;
  for (std::size_t t = 1; t < threads; ++t) {
    try {
      helpers.emplace_back(work);
    } catch (const std::system_error&) {
      break;  // no thread to be had: fewer do the work
    }
  }
  work();
  for (std::thread& helper : helpers) helper.join();
  for (const Picture& picture : pictures) {
    if (picture.error) std::rethrow_exception(picture.error);
  }
}

}  // namespace

std::string panel_label(const char* letter, const RenderOptions& options, const Frame& frame) {
  // "notes, falloff=gl": a space after each comma, where a narrow panel's label may wrap.
  std::string rules;
  for (const char c : options.rules) rules += c == ',' ? std::string(", ") : std::string(1, c);
  std::string label = std::string(letter) + ": " + options.pipeline + ", rules " + rules;
  if (!options.shading.empty()) label += ", " + options.shading;
  if (!frame.device.renderer.empty()) {
    label += "\n" + options.context + ", " +
             frame.device.renderer.substr(0, frame.device.renderer.find(' '));
  }
  return label;
}

void write_diff_folder(OutputFolder& out, const DiffSide& a, const DiffSide& b,
                       const CompareResult& result, const ComparePolicy& policy,
                       const std::string& scene_name, PhaseClock* clock, bool judged) {
  write_diff_folder(out, {a.frame, panel_label("A", a.options, a.frame), side_info(a)},
                    {b.frame, panel_label("B", b.options, b.frame), side_info(b)}, result, policy,
                    scene_name, clock, judged);
}

void write_diff_folder(OutputFolder& out, const FolderSide& a, const FolderSide& b,
                       const CompareResult& result, const ComparePolicy& policy,
                       const std::string& scene_name, PhaseClock* clock, bool judged) {
  // The frames' own pixels, not copies: at 4K each is 33 MB.
  const ImageView image_a(a.frame.width, a.frame.height, a.frame.colour);
  const ImageView image_b(b.frame.width, b.frame.height, b.frame.colour);
  // heatmap.png and mask.png lie pixel for pixel over a.png and b.png; their scale and key are
  // in the composite, whose last two panels are the same pictures with them drawn underneath.
  const Image heatmap = error_map(result);
  if (clock) clock->lap("heatmap");
  const std::string heatmap_label =
      "difference (log scale), max " + std::to_string(result.max_abs_overall);
  std::vector<Picture> pictures = {
      {"composite.png",
       [&](Image& made) -> ImageView {
         const Image scaled_heatmap = error_heatmap(result), keyed_mask = cause_mask(result);
         made = composite({{image_a, a.label},
                           {image_b, b.label},
                           {&scaled_heatmap, heatmap_label},
                           {&keyed_mask, "cause of each difference"}},
                          figures_text(result, judged));
         return made;
       }},
      {"a.png", [&](Image&) { return image_a; }},
      {"b.png", [&](Image&) { return image_b; }},
      {"heatmap.png", [&](Image&) -> ImageView { return heatmap; }},
      {"mask.png", [&](Image& made) -> ImageView { return made = cause_map_picture(result); }},
  };
  save_pictures(out, pictures);
  if (clock) {
    for (const Picture& picture : pictures) {
      clock->note(std::string("  ") + picture.name + " (in parallel)", picture.ms);
    }
    clock->lap("pictures made and written");
  }
  out.write("report.json", diff_report_json(result, policy, a.info, b.info, scene_name) + "\n");
  if (clock) clock->lap("report.json");
  out.write("report.html",
            diff_report_html(result, policy, a.info, b.info, scene_name, out.staging()));
  if (clock) clock->lap("report.html");
}

}  // namespace pipediff
