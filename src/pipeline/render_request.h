// RenderRequest: what a pipeline is asked to draw, the same for every pipeline. The scene's own
// settings are the defaults; the command line overrides them.
#pragma once

#include <string>

#include "pipeline/rules.h"
#include "scene/scene.h"

namespace pipediff {

struct RenderRequest {
  Shading shading = Shading::phong;
  int width = 512;
  int height = 512;
  bool wireframe = false;
  PipelineRules rules;
  std::string context = "egl";  // GL pipelines: egl or osmesa
  bool verbose = false;         // pipelines may report what they built and how long it took
  // cpu-ray only: hard shadows from point lights, or soft ones from lights grown to spheres of
  // light_radius (0: 2% of the scene's size) sampled shadow_samples times (seeded: the same
  // picture every run).
  bool shadows = false;
  int shadow_samples = 0;
  float light_radius = 0.0f;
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
