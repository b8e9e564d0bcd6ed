// The notes' vertex stage: camera space (2.3), the near plane (3.5), projection (3.4, 3.4.1).
#include "raster/vertex_stage.h"

namespace pipediff {

CameraVertex lerp(const CameraVertex& a, const CameraVertex& b, float t) {
  return {pipediff::lerp(a.camera, b.camera, t), lerp(a.v, b.v, t)};
}

std::vector<CameraVertex> clip_near(const std::vector<CameraVertex>& polygon, float near) {
  std::vector<CameraVertex> out;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const CameraVertex& a = polygon[i];
    const CameraVertex& b = polygon[(i + 1) % polygon.size()];
    const float da = -a.camera.z - near, db = -b.camera.z - near;
    if (da >= 0.0f) out.push_back(a);
    if ((da >= 0.0f) != (db >= 0.0f)) out.push_back(lerp(a, b, da / (da - db)));
  }
  return out;
}

NotesVertexStage::NotesVertexStage(const Scene& scene, const RenderRequest& request)
    : camera_(scene.camera),
      rules_(request.rules),
      plane_(image_plane(scene.camera, request.width, request.height)),
      height_(request.height) {
  const DepthRange range = scene_depth_range(scene);
  near_distance_ = range.near_distance;
  depth_ = depth_mapping(range, scene.camera.focal_length);
}

CameraVertex NotesVertexStage::corner(glm::vec3 world, const Varyings& v) const {
  return {world_to_camera(camera_, world), v};
}

RasterVertex NotesVertexStage::to_raster(const CameraVertex& c, const Surface& surface) const {
  const glm::vec2 pixel = project_to_pixel(c.camera, plane_);
  // GL's window coordinates of the notes' projection, for GL's lines (llvmpipe/lines.h).
  RasterVertex r{pixel, c.v, {pixel.x + 0.5f, float(height_) - 0.5f - pixel.y}};
  // notes 3.4's w = f + |z|: perspective-correct attributes travel divided by it.
  if (rules_.interpolation == Interpolation::perspective) {
    to_perspective_form(r.v, 1.0f / (plane_.focal_length - c.camera.z), surface);
  }
  r.v.inverse_depth = rules_.depth == DepthRule::window_z24
                          ? window_depth(depth_, plane_.focal_length, c.camera.z)
                          : inverse_depth(c.camera);
  return r;
}

void NotesVertexStage::triangle(const ShadedTriangle& shaded, std::uint32_t primitive,
                                ScreenPrimitives& out) const {
  const std::array<CameraVertex, 3> corners = {corner(shaded.positions[0], shaded.corners[0]),
                                               corner(shaded.positions[1], shaded.corners[1]),
                                               corner(shaded.positions[2], shaded.corners[2])};
  bool any_near = false;
  for (const CameraVertex& c : corners) any_near = any_near || -c.camera.z < near_distance_;
  if (culled_behind_camera(rules_.near_plane, corners)) return;  // notes 3.5
  const Surface& surface = shaded.surface;
  if (rules_.near_plane == NearPlane::clip && any_near) {
    // GL's near plane: cut the triangle there and draw what is left as a fan.
    const std::vector<CameraVertex> polygon =
        clip_near({corners.begin(), corners.end()}, near_distance_);
    for (std::size_t i = 1; i + 1 < polygon.size(); ++i) {
      emit_triangle(rules_.faces,
                    {to_raster(polygon[0], surface), to_raster(polygon[i], surface),
                     to_raster(polygon[i + 1], surface)},
                    surface, primitive, out);
    }
    return;
  }
  emit_triangle(rules_.faces,
                {to_raster(corners[0], surface), to_raster(corners[1], surface),
                 to_raster(corners[2], surface)},
                surface, primitive, out);
}

}  // namespace pipediff
