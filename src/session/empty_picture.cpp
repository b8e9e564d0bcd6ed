#include "session/empty_picture.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "scene/camera.h"

namespace pipediff {
namespace {

std::string vec(glm::vec3 v) {
  char text[96];
  v += glm::vec3(0.0f);  // -0 prints as 0
  std::snprintf(text, sizeof text, "(%.3g, %.3g, %.3g)", v.x, v.y, v.z);
  return text;
}

}  // namespace

bool covers_nothing(const Frame& frame) {
  if (frame.primitive.empty()) return false;
  return std::all_of(frame.primitive.begin(), frame.primitive.end(),
                     [](std::uint32_t id) { return id == Frame::no_primitive; });
}

std::string why_nothing_is_covered(const Scene& scene, const RenderRequest& request) {
  std::vector<glm::vec3> world;
  for (const Instance& instance : scene.instances) {
    for (const glm::vec3& p : scene.meshes[instance.mesh].positions)
      world.emplace_back(instance.model_to_world * glm::vec4(p, 1.0f));
  }
  if (world.empty()) return "the scene has no vertices";
  glm::vec3 low = world.front(), high = world.front();
  for (const glm::vec3& p : world) {
    low = glm::min(low, p);
    high = glm::max(high, p);
  }
  const glm::vec3 centre = (low + high) * 0.5f;
  const Camera& camera = scene.camera;
  // The camera looks down its -z (notes 2.2: the third column points from the scene into it).
  const glm::vec3 looks_along = -camera.orientation[2];
  const std::string where = "the camera at " + vec(camera.position) + " looks along " +
                            vec(looks_along) + "; the model's bounds run from " + vec(low) +
                            " to " + vec(high);

  int behind = 0, inside = 0;
  const float scale = pixels_per_unit(camera, request.height) * camera.focal_length;
  for (const glm::vec3& p : world) {
    const glm::vec3 c = world_to_camera(camera, p);
    if (behind_camera(c)) {
      ++behind;
      continue;
    }
    // notes 3.4: the image plane at the focal length, centred, y down.
    const float x = scale * c.x / -c.z + 0.5f * float(request.width);
    const float y = -scale * c.y / -c.z + 0.5f * float(request.height);
    inside += x >= 0 && x < float(request.width) && y >= 0 && y < float(request.height);
  }
  const int n = int(world.size());
  if (behind == n) {
    return "every vertex is behind the camera: " + where +
           "; point camera.look_at at the model (its centre is " + vec(centre) + ")";
  }
  if (behind > 0 && request.rules.near_plane == NearPlane::cull) {
    return std::to_string(behind) + " of " + std::to_string(n) +
           " vertices are behind the camera and the notes cull every triangle with one "
           "(near=cull; near=clip clips them): " +
           where;
  }
  if (inside == 0) {
    return "no vertex projects into the " + std::to_string(request.width) + "x" +
           std::to_string(request.height) + " image, so the model lies outside the view: " + where +
           "; point camera.look_at at " + vec(centre) + " or widen camera.plane_height";
  }
  if (request.rules.faces == Faces::cull_back) {
    return "every triangle in view faces away from the camera and faces=cull-back culls it: " +
           where;
  }
  return std::to_string(inside) +
         " vertices project into the image but no triangle covers a "
         "pixel centre: the model may be too small at this size (" +
         where + ")";
}

}  // namespace pipediff
