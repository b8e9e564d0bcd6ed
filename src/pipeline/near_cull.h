// notes 3.5 under the near=cull rule: a triangle with a vertex behind the camera is not drawn at
// all. Which triangles that drops depends on the camera, so renderers that keep the scene's
// geometry across renders (GL buffers, a BVH) rebuild it only when this set changes.
#pragma once

#include <vector>

#include "pipeline/rules.h"
#include "scene/scene.h"

namespace pipediff {

// By scene-wide triangle index (the triangles of every instance in order): true where the
// triangle is dropped. All false under near=clip, where every triangle is drawn.
std::vector<bool> triangles_culled_by_near_rule(const Scene& scene, NearPlane rule);

}  // namespace pipediff
