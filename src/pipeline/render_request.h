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
  int point_size = 0;  // pixels across an OBJ point, 1 to max_point_size; 0: point_pixels decides
  PipelineRules rules;
  Shadows shadows;
};

// How many pixels across an OBJ point (`p`) is drawn: the request's size, or one that shows the
// point at any image size, the image's shorter side over 128 (4 at 512x512, 8 at 1080p), at
// least 2. GL draws a point as a square of that side (gl-fixed and gl-shader set glPointSize).
inline int point_pixels(const RenderRequest& request) {
  if (request.point_size > 0) return request.point_size;
  const int shorter = request.width < request.height ? request.width : request.height;
  const int fitted = (shorter + 64) / 128;
  return fitted < 2 ? 2 : fitted > max_point_size ? max_point_size : fitted;
}

inline RenderRequest request_from_scene(const Scene& scene) {
  RenderRequest request;
  request.shading = scene.settings.shading;
  request.width = scene.settings.width;
  request.height = scene.settings.height;
  request.wireframe = scene.settings.wireframe;
  request.point_size = scene.settings.point_size;
  return request;
}

}  // namespace pipediff
