// RenderRequest: what a pipeline is asked to draw, the same for every pipeline; a pipeline that
// cannot do part of it refuses it (capabilities.h). The scene's own settings are the defaults;
// the command line overrides them. How a renderer is made (its GL context) is not part of a
// request: see registry/registry.h.
#pragma once

#include "pipeline/rules.h"
#include "scene/scene.h"

namespace pipediff {

// Shadows from the point lights: hard, or soft from each light grown to a sphere of
// `light_radius` (0: 2% of the scene's size) sampled `samples` times, seeded so that the picture
// is the same on every run. Only a ray caster can follow them.
struct Shadows {
  bool enabled = false;
  int samples = 0;  // 0: hard shadows
  float light_radius = 0.0f;
};

struct RenderRequest {
  Shading shading = Shading::phong;
  int width = 512;
  int height = 512;
  bool wireframe = false;
  PipelineRules rules;
  Shadows shadows;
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
