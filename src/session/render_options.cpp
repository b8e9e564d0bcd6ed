// Shared rendering options: parsing, validation and the verbose summary.
#include "session/render_options.h"

#include "session/empty_picture.h"

#include <charconv>
#include <cmath>
#include <cstdio>

#include "base/error.h"
#include "base/warnings.h"
#include "pipeline/capabilities.h"
#include "pipeline/rules.h"
#include "scene/scene_file.h"
#include "scene/scene_info.h"
#include "session/empty_picture.h"
#include "session/progress_line.h"

namespace pipediff {
namespace {

Shading parse_shading(const std::string& name) {
  Shading shading;
  if (!shading_named(name, shading)) throw InputError("--shading: " + unknown_shading(name));
  return shading;
}

void parse_size(const std::string& text, int& width, int& height) {
  const ImageSize size = parse_image_size(text, "--size");
  width = size.width;
  height = size.height;
}

std::string rules_help() {
  std::string help = "notes, gl, or RULE=VALUE,... (after a preset: gl,faces=cull-back). Rules:";
  for (const RuleDescriptor& rule : rule_descriptors()) {
    help.append("\n  ").append(rule.name).append("=");
    for (int v = 0; v < rule.value_count; ++v) help.append(v ? "|" : "").append(rule.labels[v]);
  }
  return help;
}

}  // namespace

void add_render_options(CLI::App& command, RenderOptions& options, bool with_pipeline) {
  command
      .add_option(
          "--scene", options.scene,
          "built-in name (cornell, cornell-textured, sphere, bunnies), scene .json or model .obj")
      ->required();
  if (with_pipeline) {
    command
        .add_option("--pipeline", options.pipeline, "cpu-raster, cpu-ray, gl-shader or gl-fixed")
        ->capture_default_str();
  }
  command.add_option("--context", options.context, "GL context for GL pipelines: egl or osmesa")
      ->capture_default_str();
  command.add_option("--rules", options.rules, rules_help())->capture_default_str();
  command.add_option("--shading", options.shading, "flat, gouraud or phong (default: the scene's)");
  command.add_option("--size", options.size, "image size WxH (default: the scene's)");
  command
      .add_option("--threads", options.threads,
                  "threads to draw on, for cpu-raster, cpu-ray and llvmpipe alike (default: the "
                  "machine's cores); the picture is the same on any count")
      ->check(CLI::Range(1, 256));
  command.add_flag("--wireframe", options.wireframe, "stroke triangle edges instead of filling");
  command
      .add_option("--point-size", options.point_size,
                  "pixels across an OBJ point (default: the scene's point_size, else the image's "
                  "shorter side / 128, at least 2)")
      ->check(CLI::Range(1, max_point_size));
  command.add_flag("-v,--verbose", options.verbose, "print the scene, the rules and what was kept");
  command.add_flag("--shadows", options.shadows, "cpu-ray: hard shadows from the point lights");
  command
      .add_option("--soft-shadows", options.soft_shadows,
                  "cpu-ray: soft shadows, N seeded samples of each light grown to a sphere")
      ->check(CLI::Range(1, 4096));
  command
      .add_option("--light-radius", options.light_radius,
                  "cpu-ray: the lights' radius for --soft-shadows (default: 2% of the scene)")
      ->check(CLI::Validator(
          [](std::string& text) {
            float r = 0.0f;
            const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), r);
            const bool ok = error == std::errc() && end == text.data() + text.size() &&
                            std::isfinite(r) && r > 0.0f;
            return ok ? std::string() : "must be a positive finite number, not '" + text + "'";
          },
          "RADIUS > 0"));
}

Scene load_render_scene(const RenderOptions& options) {
  Scene scene = load_scene(options.scene);
  SceneStats stats = scene_stats(scene);
  if (stats.triangles + stats.lines + stats.points == 0) {
    if (stats.vertices == 0) {
      throw InputError(options.scene, 0,
                       "has no vertices, faces, lines or points: nothing to render");
    }
    // A point cloud: its vertices are all there is to draw.
    for (Mesh& mesh : scene.meshes) {
      for (int i = 0; i < int(mesh.positions.size()); ++i) mesh.points.push_back(i);
    }
    warn(options.scene + ": no faces, lines or points; drawing its " +
         std::to_string(stats.vertices) + " vertices as points");
    stats = scene_stats(scene);
  }
  if (stats.triangles > 0 && stats.degenerate_triangles == stats.triangles &&
      stats.lines + stats.points == 0) {
    warn(options.scene + ": every one of its " + std::to_string(stats.triangles) +
         " triangles has zero area; the picture will show none of them");
  }
  if (options.verbose) {
    std::fprintf(stderr,
                 "scene %s: %zu vertices, %zu triangles, %zu lines, %zu points, %zu materials, "
                 "%zu textures, %zu lights\n",
                 options.scene.c_str(), stats.vertices, stats.triangles, stats.lines, stats.points,
                 stats.materials, stats.textures, scene.lights.size());
  }
  return scene;
}

PreparedSide prepare_side(const RenderOptions& options, const Scene& scene) {
  PreparedSide side;
  side.pipeline = &find_pipeline(options.pipeline);
  side.renderer.context = options.context;
  side.renderer.threads = options.threads;
  check_renderer_options(side.renderer);
  const RuleRequest rules = fit_rules(options.rules, *side.pipeline);
  RenderRequest& request = side.request;
  request = request_from_scene(scene);
  request.rules = rules.rules;
  side.kept_rules = rules.kept;
  if (!options.shading.empty()) request.shading = parse_shading(options.shading);
  if (!options.size.empty()) parse_size(options.size, request.width, request.height);
  request.wireframe = request.wireframe || options.wireframe;
  if (options.point_size > 0) request.point_size = options.point_size;
  request.shadows = {options.shadows || options.soft_shadows > 0, options.soft_shadows,
                     options.light_radius};
  check_request(*side.pipeline, request);
  const std::string name(side.pipeline->pipeline);
  if (!side.pipeline->lines_and_points) {
    std::size_t lines = 0, points = 0;
    for (const Instance& instance : scene.instances) {
      lines += scene.meshes[instance.mesh].lines.size();
      points += scene.meshes[instance.mesh].points.size();
    }
    if (lines + points > 0) {
      note(name + " leaves out this scene's " + std::to_string(lines) + " OBJ lines and " +
           std::to_string(points) +
           " points: " + std::string(side.pipeline->lines_and_points_limit));
    }
  }
  if (options.verbose) {
    for (const std::string& kept : rules.kept) note(name + ": rule " + kept);
  } else if (!rules.kept.empty()) {
    // One line: the rules without their reasons ("coverage=pixel-centre (gl-fixed cannot do
    // rakes)"), which -v gives.
    std::string list;
    for (const std::string& kept : rules.kept) {
      list += (list.empty() ? "" : ", ") + kept.substr(0, kept.find(" ("));
    }
    note(name + " keeps " + std::to_string(rules.kept.size()) +
         (rules.kept.size() == 1 ? " rule" : " rules") +
         " at its own value, as it cannot follow the one asked: " + list + " (-v says why)");
  }
  if (options.verbose) {
    std::fprintf(stderr, "pipeline %s, %s shading%s, %dx%d\nrules %s\n", name.c_str(),
                 shading_name(request.shading), request.wireframe ? ", wireframe" : "",
                 request.width, request.height, describe_rules(request.rules).c_str());
  }
  return side;
}

void check_render_options(const RenderOptions& options) {
  find_pipeline(options.pipeline);
  check_renderer_options({options.context});
  if (options.light_radius > 0.0f && options.soft_shadows == 0) {
    throw InputError(
        "--light-radius has no effect without --soft-shadows N: only soft shadows grow the lights "
        "to spheres");
  }
}

Renderer& Renderers::for_side(const PreparedSide& side, const Scene& scene, PhaseClock* clock) {
  const std::string pipeline(side.pipeline->pipeline);
  // CPU pipelines ignore the context: one renderer serves both.
  const std::string context = side.pipeline->gl_context ? side.renderer.context : "";
  for (const Entry& entry : entries_) {
    if (entry.pipeline == pipeline && entry.context == context) return *entry.renderer;
  }
  entries_.push_back({pipeline, context, create_renderer(pipeline, side.renderer)});
  if (clock) clock->lap(pipeline + (context.empty() ? ": renderer" : ": renderer and GL context"));
  entries_.back().renderer->load(scene);
  if (clock) clock->lap(pipeline + ": scene loaded");
  return *entries_.back().renderer;
}

Frame render_side(Renderers& renderers, const PreparedSide& side, const Scene& scene, bool verbose,
                  PhaseClock* clock, ProgressLine* progress) {
  Renderer& renderer = renderers.for_side(side, scene, clock);
  // The renderer tells `progress` its steps while it draws this frame, thrown or not, and no
  // one after.
  struct Listening {
    Renderer& renderer;
    ~Listening() { renderer.set_progress({}); }
  } listening{renderer};
  if (progress) {
    renderer.set_progress(
        [progress](std::string_view step, double fraction) { progress->step(step, fraction); });
  }
  Frame frame = renderer.render(side.request);
  if (clock) clock->lap(std::string(side.pipeline->pipeline) + ": frame");
  if (covers_nothing(frame)) {
    warn(std::string(side.pipeline->pipeline) +
         " drew nothing (no pixel covered): " + why_nothing_is_covered(scene, side.request));
  }
  if (verbose && !renderer.report().empty()) {
    std::fprintf(stderr, "%s\n", renderer.report().c_str());
  }
  if (verbose && !frame.device.renderer.empty()) {
    std::fprintf(stderr, "gl %s: %s | %s | %s\n", frame.device.platform.c_str(),
                 frame.device.vendor.c_str(), frame.device.renderer.c_str(),
                 frame.device.version.c_str());
  }
  return frame;
}

}  // namespace pipediff
