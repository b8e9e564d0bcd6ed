// The options that every rendering command shares (render, diff, explain), and the one place that
// turns them into a scene, a pipeline and a request.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "pipeline/renderer.h"
#include "registry/registry.h"
#include "scene/scene.h"
#include "session/phase_clock.h"

namespace pipediff {

class ProgressLine;

struct RenderOptions {
  std::string scene;
  std::string pipeline = "cpu-raster";
  std::string context = "egl";
  std::string rules = "notes";
  std::string shading;  // empty: the scene's own
  std::string size;     // WxH; empty: the scene's own
  bool wireframe = false;
  int point_size = 0;  // 0: the scene's, else fitted to the image (point_pixels)
  bool verbose = false;
  bool shadows = false;
  int soft_shadows = 0;
  float light_radius = 0.0f;
  int threads = 0;  // 0: the machine's cores
};

// `with_pipeline`: render takes --pipeline; diff takes --a and --b instead.
void add_render_options(CLI::App& command, RenderOptions& options, bool with_pipeline = true);

// One pipeline's part: which pipeline, how its renderer is made, what it will draw.
struct PreparedSide {
  const PipelineCapabilities* pipeline = nullptr;
  RendererOptions renderer;
  RenderRequest request;
  std::vector<std::string> kept_rules;  // rules the pipeline held at its own value
};

// Each checks everything before any pixel is drawn and throws InputError on bad input.
Scene load_render_scene(const RenderOptions& options);
// Prints the rules the pipeline kept (and, verbose, the request) on stderr.
PreparedSide prepare_side(const RenderOptions& options, const Scene& scene);
// Options are checked before the scene is loaded, so a typo fails fast.
void check_render_options(const RenderOptions& options);

// The renderers of one command, one per pipeline and context: two sides that name the same
// pipeline share one (its programs, buffers and BVH).
class Renderers {
 public:
  // The renderer for `side`, made and loaded with `scene` the first time (each a lap of
  // `clock`, when there is one).
  Renderer& for_side(const PreparedSide& side, const Scene& scene, PhaseClock* clock = nullptr);

 private:
  struct Entry {
    std::string pipeline, context;
    std::unique_ptr<Renderer> renderer;
  };
  std::vector<Entry> entries_;
};

// Draws the side and, verbose, says what drew it on stderr; the renderer's set-up and the frame
// are laps of `clock`, when there is one, and its steps (cpu-ray's BVH and rays) go to
// `progress`'s line.
Frame render_side(Renderers& renderers, const PreparedSide& side, const Scene& scene, bool verbose,
                  PhaseClock* clock = nullptr, ProgressLine* progress = nullptr);

}  // namespace pipediff
