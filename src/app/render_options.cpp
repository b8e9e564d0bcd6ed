// Shared rendering options: parsing, validation and the verbose summary.
#include "render_options.h"

#include <charconv>
#include <cstdio>

#include "base/error.h"
#include "pipeline/rules.h"
#include "scene/scene_file.h"
#include "scene/scene_info.h"

namespace pipediff {
namespace {

Shading parse_shading(const std::string& name) {
  if (name == "flat") return Shading::flat;
  if (name == "gouraud") return Shading::gouraud;
  if (name == "phong") return Shading::phong;
  throw InputError("--shading: unknown mode '" + name + "'; use flat, gouraud or phong");
}

void parse_size(const std::string& text, int& width, int& height) {
  const auto x = text.find('x');
  const char* end = text.data() + text.size();
  long long w = 0, h = 0;
  const bool ok = x != std::string::npos &&
                  std::from_chars(text.data(), text.data() + x, w).ptr == text.data() + x &&
                  std::from_chars(text.data() + x + 1, end, h).ptr == end;
  if (!ok) throw InputError("--size: '" + text + "' is not WIDTHxHEIGHT, for example 640x480");
  check_image_size(int(std::min(w, 1ll << 30)), int(std::min(h, 1ll << 30)), "--size");
  width = int(w);
  height = int(h);
}

std::string rules_help() {
  std::string help = "notes, gl, or RULE=VALUE,... (after a preset: gl,faces=cull-back). Rules:";
  for (const RuleInfo& rule : rule_table()) {
    help.append("\n  ").append(rule.name).append("=");
    for (std::size_t v = 0; v < rule.values.size(); ++v) {
      help.append(v ? "|" : "").append(rule.values[v]);
    }
  }
  return help;
}

}  // namespace

const char* shading_name(Shading shading) {
  switch (shading) {
    case Shading::flat: return "flat";
    case Shading::gouraud: return "gouraud";
    case Shading::phong: return "phong";
  }
  return "?";
}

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
  command.add_flag("--wireframe", options.wireframe, "stroke triangle edges instead of filling");
  command.add_flag("-v,--verbose", options.verbose, "print the scene, the rules and what was kept");
  command.add_flag("--shadows", options.shadows, "cpu-ray: hard shadows from the point lights");
  command
      .add_option("--soft-shadows", options.soft_shadows,
                  "cpu-ray: soft shadows, N seeded samples of each light grown to a sphere")
      ->check(CLI::Range(1, 4096));
  command
      .add_option("--light-radius", options.light_radius,
                  "cpu-ray: the lights' radius for --soft-shadows (default: 2% of the scene)")
      ->check(CLI::PositiveNumber);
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
  if (options.context != "egl" && options.context != "osmesa") {
    throw InputError("--context: unknown context '" + options.context + "'; use egl or osmesa");
  }
  const RuleRequest rules =
      resolve_rules(options.rules, side.pipeline->supports, side.pipeline->name);
  RenderRequest& request = side.request;
  request = request_from_scene(scene);
  request.rules = rules.rules;
  request.context = options.context;
  side.kept_rules = rules.kept;
  if (!options.shading.empty()) request.shading = parse_shading(options.shading);
  if (!options.size.empty()) parse_size(options.size, request.width, request.height);
  request.wireframe = request.wireframe || options.wireframe;
  request.verbose = options.verbose;
  request.shadows = options.shadows || options.soft_shadows > 0;
  request.shadow_samples = options.soft_shadows;
  request.light_radius = options.light_radius;
  if (request.shadows && side.pipeline->name != "cpu-ray") {
    throw InputError("--shadows: only cpu-ray casts shadows; " + side.pipeline->name +
                     " lights every point from every light");
  }
  if (!side.pipeline->can_shade(request.shading)) {
    throw InputError(side.pipeline->name + " cannot do " + shading_name(request.shading) +
                     " shading; " + side.pipeline->shading_limit);
  }
  for (const std::string& kept : rules.kept) {
    std::fprintf(stderr, "pipediff: note: %s: rule %s\n", side.pipeline->name.c_str(),
                 kept.c_str());
  }
  if (options.verbose) {
    std::fprintf(stderr, "pipeline %s, %s shading%s, %dx%d\nrules %s\n",
                 side.pipeline->name.c_str(), shading_name(request.shading),
                 request.wireframe ? ", wireframe" : "", request.width, request.height,
                 describe_rules(request.rules).c_str());
  }
  return side;
}

PreparedRender prepare_render(const RenderOptions& options) {
  // Options are checked before the scene is loaded, so a typo fails fast.
  find_pipeline(options.pipeline);
  PreparedRender prepared;
  prepared.scene = load_render_scene(options);
  prepared.side = prepare_side(options, prepared.scene);
  return prepared;
}

}  // namespace pipediff
