// RenderRequest: what a pipeline is asked to draw, the same for every pipeline. The scene's own
// settings are the defaults; the command line overrides them.
#pragma once

#include <string>

#include "pipeline_rules.h"
#include "scene.h"

namespace pipediff {

struct RenderRequest {
  Shading shading = Shading::phong;
  int width = 512;
  int height = 512;
  bool wireframe = false;
  PipelineRules rules;
  std::string context = "egl";  // GL pipelines: egl or osmesa
};

inline RenderRequest request_from_scene(const Scene& scene) {
  RenderRequest request;
  request.shading = scene.settings.shading;
  request.width = scene.settings.width;
  request.height = scene.settings.height;
  request.wireframe = scene.settings.wireframe;
  return request;
}

}  // namespace pipediff
