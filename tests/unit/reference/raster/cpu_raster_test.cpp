// cpu-raster end to end on small hand-built scenes: depth order, culling, ids, shading modes.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "raster/cpu_raster.h"
#include "render_once.h"
#include "scene/camera.h"

using namespace pipediff;

namespace {

// One frame through a fresh cpu-raster renderer.
Frame render_cpu_raster(const Scene& scene, const RenderRequest& request) {
  return test::render_once(make_cpu_raster_renderer(2), scene, request);
}

// A camera at the origin looking down -z with f = 1 and a 64-pixel image plane one unit high.
Scene empty_scene() {
  Scene scene;
  scene.camera.position = {0, 0, 0};
  scene.camera.orientation = glm::mat3(1.0f);
  scene.camera.focal_length = 1.0f;
  scene.camera.plane_height = 1.0f;
  scene.settings.ambient = 1.0f;  // floor of 1: every lit colour is its material's Kd
  scene.lights.push_back({{0, 0, 0}, glm::vec3(1.0f), 1.0f});
  return scene;
}

// A square facing the camera (counter-clockwise seen from +z) at depth z, half-size h.
int add_square(Scene& scene, float z, float h, glm::vec3 colour) {
  Mesh mesh;
  mesh.positions = {{-h, -h, z}, {h, -h, z}, {h, h, z}, {-h, h, z}};
  const int material = int(scene.materials.size());
  scene.materials.push_back({"m", colour, glm::vec3(0.0f), 1.0f, -1});
  mesh.triangles.push_back({{Corner{0}, Corner{1}, Corner{2}}, material});
  mesh.triangles.push_back({{Corner{0}, Corner{2}, Corner{3}}, material});
  scene.meshes.push_back(mesh);
  scene.instances.push_back({int(scene.meshes.size()) - 1, glm::mat4(1.0f)});
  return int(scene.instances.size()) - 1;
}

RenderRequest request(Shading shading = Shading::flat) {
  RenderRequest r;
  r.shading = shading;
  r.width = 64;
  r.height = 64;
  return r;
}

// A triangle with one corner behind the camera (z = +1) and two in front of it.
Scene crossing_the_camera_plane() {
  Scene scene = empty_scene();
  Mesh mesh;
  mesh.positions = {{-1, -1, -2}, {1, -1, -2}, {0, 1, 1}};
  mesh.triangles.push_back({{Corner{0}, Corner{1}, Corner{2}}, -1});
  scene.meshes.push_back(mesh);
  scene.instances.push_back({0, glm::mat4(1.0f)});
  return scene;
}

Rgba8 centre(const Frame& f) { return f.colour[f.index(32, 32)]; }

}  // namespace

TEST(CpuRaster, NearerByInverseDepthWinsInEitherDrawingOrder) {
  for (bool near_first : {true, false}) {
    Scene scene = empty_scene();
    if (near_first) {
      add_square(scene, -2.0f, 0.5f, {1, 0, 0});
      add_square(scene, -4.0f, 1.0f, {0, 0, 1});
    } else {
      add_square(scene, -4.0f, 1.0f, {0, 0, 1});
      add_square(scene, -2.0f, 0.5f, {1, 0, 0});
    }
    const Frame frame = render_cpu_raster(scene, request());
    EXPECT_EQ(centre(frame), (Rgba8{255, 0, 0, 255})) << "near first: " << near_first;
    EXPECT_FLOAT_EQ(frame.depth[frame.index(32, 32)], 0.5f);  // notes 3.4.1: 1/|z| = 1/2
  }
}

TEST(CpuRaster, ATriangleWithAVertexBehindTheCameraIsCulled) {
  // notes 3.5: one corner at z = +1 drops the whole triangle, though most of it is in front.
  Scene scene = crossing_the_camera_plane();
  const Frame frame = render_cpu_raster(scene, request());
  for (std::uint32_t id : frame.primitive) EXPECT_EQ(id, Frame::no_primitive);
  // Moved fully in front, it is drawn.
  scene.meshes[0].positions[2].z = -2.0f;
  const Frame drawn = render_cpu_raster(scene, request());
  EXPECT_EQ(drawn.primitive[drawn.index(32, 32)], 0u);
}

TEST(CpuRaster, BackFaceCullingIsAChoice) {
  Scene scene = empty_scene();
  add_square(scene, -2.0f, 0.5f, {1, 1, 1});
  // Turned around (rotated 180 degrees about y, then pushed back to z = -2): now clockwise.
  scene.instances[0].model_to_world = glm::translate(glm::mat4(1.0f), {0, 0, -4}) *
                                      glm::rotate(glm::mat4(1.0f), glm::radians(180.0f), {0, 1, 0});
  RenderRequest r = request();
  EXPECT_NE(render_cpu_raster(scene, r).primitive[32 * 64 + 32], Frame::no_primitive);
  r.rules.faces = Faces::cull_back;
  EXPECT_EQ(render_cpu_raster(scene, r).primitive[32 * 64 + 32], Frame::no_primitive);
  scene.instances[0].model_to_world = glm::mat4(1.0f);  // facing the camera again
  EXPECT_NE(render_cpu_raster(scene, r).primitive[32 * 64 + 32], Frame::no_primitive);
}

TEST(CpuRaster, PrimitiveIdsCountTrianglesAcrossInstances) {
  Scene scene = empty_scene();
  add_square(scene, -4.0f, 5.0f, {0, 0, 1});  // triangles 0 and 1, filling the image
  add_square(scene, -2.0f, 0.2f, {1, 0, 0});  // triangles 2 and 3, in front at the centre
  const Frame frame = render_cpu_raster(scene, request());
  const std::uint32_t middle = frame.primitive[frame.index(32, 32)];
  EXPECT_TRUE(middle == 2u || middle == 3u) << middle;
  // Away from the centre, only the big square: triangle 0 is below its diagonal from the
  // bottom left to the top right (pixel y points down), triangle 1 above it.
  EXPECT_EQ(frame.primitive[frame.index(60, 60)], 0u);
  EXPECT_EQ(frame.primitive[frame.index(4, 4)], 1u);
}

TEST(CpuRaster, GouraudInterpolatesVertexLightAndPhongLightsEachPixel) {
  // A light close to the middle of a large square: Phong sees the bright centre, Gouraud only
  // interpolates the four dim corners, so Phong is brighter at the centre.
  Scene scene = empty_scene();
  scene.settings.ambient = 0.0f;
  add_square(scene, -3.0f, 2.0f, {1, 1, 1});
  scene.lights[0] = {{0, 0, -2.5f}, glm::vec3(1.0f), 4.0f * 3.14159265f * 0.25f};  // P = 1 at 0.5
  const Frame gouraud = render_cpu_raster(scene, request(Shading::gouraud));
  const Frame phong = render_cpu_raster(scene, request(Shading::phong));
  // Straight below the light P = 1 and N.L = 1; the rakes' affine steps put the centre pixel's
  // point slightly off the axis, so a little under 255.
  EXPECT_GE(centre(phong).r, 240);
  EXPECT_LT(centre(gouraud).r, 40);
}

TEST(CpuRaster, WireframeStrokesOnlyTheEdges) {
  Scene scene = empty_scene();
  add_square(scene, -2.0f, 0.5f, {1, 1, 1});
  RenderRequest r = request();
  r.wireframe = true;
  const Frame frame = render_cpu_raster(scene, r);
  EXPECT_EQ(frame.primitive[frame.index(32, 40)], Frame::no_primitive);  // inside, off the diagonal
  std::size_t drawn = 0;
  for (std::uint32_t id : frame.primitive) drawn += id != Frame::no_primitive;
  // The square spans 2 * 0.5 * f/(f+|z|) = 1/3 unit = 21.3 pixels: four sides and a diagonal.
  EXPECT_GT(drawn, 60u);
  EXPECT_LT(drawn, 120u);
}

TEST(CpuRaster, ATriangleCrossingTheNearPlaneIsClippedUnderTheGlRule) {
  // One corner behind the camera: the notes cull the triangle; GL's rule cuts it at the near
  // plane and draws the rest, which still covers the middle of the image.
  Scene scene = crossing_the_camera_plane();
  RenderRequest r = request();
  r.rules.near_plane = NearPlane::clip;
  const Frame clipped = render_cpu_raster(scene, r);
  std::size_t drawn = 0;
  for (std::uint32_t id : clipped.primitive) drawn += id == 0u;
  EXPECT_GT(drawn, 200u);
  r.rules.near_plane = NearPlane::cull;
  const Frame culled = render_cpu_raster(scene, r);
  for (std::uint32_t id : culled.primitive) EXPECT_EQ(id, Frame::no_primitive);
}

TEST(CpuRaster, WindowDepthOrdersLikeInverseDepth) {
  Scene scene = empty_scene();
  add_square(scene, -2.0f, 0.5f, {1, 0, 0});
  add_square(scene, -4.0f, 1.0f, {0, 0, 1});
  RenderRequest r = request();
  r.rules.depth = DepthRule::window_z24;
  const Frame frame = render_cpu_raster(scene, r);
  EXPECT_EQ(centre(frame), (Rgba8{255, 0, 0, 255}));  // greater is nearer, as 1/|z|
  const float z = frame.depth[frame.index(32, 32)];
  EXPECT_GT(z, 0.0f);
  EXPECT_LT(z, 1.0f);
  EXPECT_LT(frame.depth[frame.index(2, 2)], z);  // the far square behind, nearer the far plane
}

TEST(CpuRaster, TheMatrixTransformCoversWhatTheNotesStepsCover) {
  // The same maths in another order: GL's one matrix moves corners by float rounding only,
  // far less than the 1/256 pixel grid, so pixel-centre coverage is the same.
  Scene scene = empty_scene();
  add_square(scene, -2.0f, 0.3f, {1, 0, 0});
  add_square(scene, -3.0f, 0.9f, {0, 0, 1});
  RenderRequest r = request();
  r.rules = gl_rules();
  r.rules.transform = Transform::notes;
  const Frame notes = render_cpu_raster(scene, r);
  r.rules.transform = Transform::matrix;
  const Frame matrix = render_cpu_raster(scene, r);
  EXPECT_EQ(notes.primitive, matrix.primitive);
  std::size_t covered = 0;
  for (std::uint32_t id : matrix.primitive) covered += id != Frame::no_primitive;
  EXPECT_GT(covered, 800u);
  for (std::size_t i = 0; i < notes.depth.size(); ++i) {
    ASSERT_NEAR(notes.depth[i], matrix.depth[i], 1e-6f) << i;
  }
}
