// The options that every rendering command shares (render, and later diff and explain), and the
// one place that turns them into a scene, a pipeline and a request.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "pipeline/render_request.h"
#include "registry/registry.h"
#include "scene/scene.h"

namespace pipediff {

struct RenderOptions {
  std::string scene;
  std::string pipeline = "cpu-raster";
  std::string context = "egl";
  std::string rules = "notes";
  std::string shading;  // empty: the scene's own
  std::string size;     // WxH; empty: the scene's own
  bool wireframe = false;
  bool verbose = false;
  bool shadows = false;
  int soft_shadows = 0;
  float light_radius = 0.0f;
};

// `with_pipeline`: render takes --pipeline; diff takes --a and --b instead.
void add_render_options(CLI::App& command, RenderOptions& options, bool with_pipeline = true);

// One pipeline's part: what it will draw and with which rules.
struct PreparedSide {
  const Pipeline* pipeline = nullptr;
  RenderRequest request;
  std::vector<std::string> kept_rules;  // rules the pipeline held at its own value
};

struct PreparedRender {
  Scene scene;
  PreparedSide side;
};

// Each checks everything before any pixel is drawn and throws InputError on bad input.
Scene load_render_scene(const RenderOptions& options);
PreparedSide prepare_side(const RenderOptions& options, const Scene& scene);
PreparedRender prepare_render(const RenderOptions& options);

const char* shading_name(Shading shading);

}  // namespace pipediff
