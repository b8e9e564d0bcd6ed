// The depth range both sides agree on: where GL's near and far planes sit for a scene, and the
// window depth GL stores. Distances are camera-space d = -z (positive in front of the camera).
#pragma once

#include "scene/scene.h"

namespace pipediff {

struct DepthRange {
  float near_distance = 0.5f;  // half the nearest vertex drawn in front of the camera
  float far_distance = 4.0f;   // twice the farthest
};

DepthRange scene_depth_range(const Scene& scene);

// clip z = a z + b with clip w = f - z (notes 3.4): normalised depth (b - a d) / (f + d) is 1
// at the near distance and -1 at the far one, so greater is nearer, ordering like 1/|z|.
struct DepthMapping {
  float a = 1.0f, b = 0.0f;
};
DepthMapping depth_mapping(const DepthRange& range, float focal_length);

// Window depth in [0, 1] of camera-space z: (ndc z + 1) / 2 with GL's default depth range.
float window_depth(const DepthMapping& mapping, float focal_length, float camera_z);

}  // namespace pipediff
