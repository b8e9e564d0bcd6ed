// The options that every rendering command shares (render, and later diff and explain), and the
// one place that turns them into a scene, a pipeline and a request.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "pipelines.h"
#include "render_request.h"
#include "scene.h"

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
};

void add_render_options(CLI::App& command, RenderOptions& options);

struct PreparedRender {
  Scene scene;
  const Pipeline* pipeline = nullptr;
  RenderRequest request;
  std::vector<std::string> kept_rules;  // rules the pipeline held at its own value
};

// Loads and checks everything before any pixel is drawn; throws InputError on bad input.
PreparedRender prepare_render(const RenderOptions& options);

const char* shading_name(Shading shading);

}  // namespace pipediff
