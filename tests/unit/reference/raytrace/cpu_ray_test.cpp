// cpu-ray end to end: it sees what cpu-raster sees (away from edges), casts hard and soft
// shadows where a hand-placed occluder hides the light, and follows its rules.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>

#include "base/error.h"
#include "raster/cpu_raster.h"
#include "raytrace/cpu_ray.h"
#include "render_once.h"
#include "scene/scene_file.h"

using namespace pipediff;

namespace {

// One frame through a fresh renderer of each pipeline.
Frame render_cpu_ray(const Scene& scene, const RenderRequest& request) {
  return test::render_once(make_cpu_ray_renderer(2), scene, request);
}
Frame render_cpu_raster(const Scene& scene, const RenderRequest& request) {
  return test::render_once(make_cpu_raster_renderer(2), scene, request);
}

// Whether any of the 8 neighbours of (x, y) shows another primitive: the pixel is on an edge.
bool on_an_edge(const Frame& f, int x, int y) {
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      const int nx = x + dx, ny = y + dy;
      if (nx < 0 || ny < 0 || nx >= f.width || ny >= f.height) continue;
      if (f.primitive[f.index(nx, ny)] != f.primitive[f.index(x, y)]) return true;
    }
  }
  return false;
}

RenderRequest with_rules(const Scene& scene, const char* spec,
                         const PipelineCapabilities& pipeline) {
  RenderRequest r = request_from_scene(scene);
  r.width = r.height = 256;
  r.rules = fit_rules(spec, pipeline).rules;
  return r;
}

// A 4 x 4 floor at y = 0 facing up, a 1 x 1 card at y = 1 above its middle, a light at y = 3
// straight above: the card's shadow covers the floor's middle. Seen from above.
Scene card_over_floor() {
  Scene scene;
  Mesh mesh;
  mesh.positions = {{-2, 0, 2},       {2, 0, 2},       {2, 0, -2},       {-2, 0, -2},
                    {-0.5f, 1, 0.5f}, {0.5f, 1, 0.5f}, {0.5f, 1, -0.5f}, {-0.5f, 1, -0.5f}};
  scene.materials.push_back({"white", glm::vec3(1.0f), glm::vec3(0.0f), 1.0f, -1});
  for (int base : {0, 4}) {
    mesh.triangles.push_back({{Corner{base}, Corner{base + 1}, Corner{base + 2}}, 0});
    mesh.triangles.push_back({{Corner{base}, Corner{base + 2}, Corner{base + 3}}, 0});
  }
  scene.meshes.push_back(mesh);
  scene.instances.push_back({0, glm::mat4(1.0f)});
  scene.lights.push_back({{0, 3, 0}, glm::vec3(1.0f), 1.0f, {1, 0, 0}});  // no falloff
  scene.camera.position = {0, 6, 0};
  scene.camera.orientation = glm::mat3(glm::vec3(1, 0, 0), glm::vec3(0, 0, -1), glm::vec3(0, 1, 0));
  scene.camera.focal_length = 1.0f;
  scene.camera.plane_height = 1.0f;
  scene.settings.ambient = 0.2f;
  return scene;
}

RenderRequest card_request() {
  RenderRequest r;
  r.shading = Shading::phong;
  r.width = r.height = 64;
  r.rules = fit_rules("gl", cpu_ray_capabilities()).rules;  // falloff gl: 1/kc = 1
  r.rules.ambient = Ambient::floor;
  return r;
}

}  // namespace

TEST(CpuRay, SeesWhatCpuRasterSeesAwayFromEdges) {
  // Same rules on both sides where both can follow them: pixel centres, perspective.
  for (Shading shading : {Shading::flat, Shading::gouraud, Shading::phong}) {
    const Scene scene = load_scene("cornell");
    RenderRequest ray = with_rules(scene, "gl", cpu_ray_capabilities());
    RenderRequest raster = ray;
    ray.shading = raster.shading = shading;
    const Frame a = render_cpu_ray(scene, ray);
    const Frame b = render_cpu_raster(scene, raster);
    std::size_t differ = 0, away_from_edges = 0, covered = 0;
    for (int y = 0; y < a.height; ++y) {
      for (int x = 0; x < a.width; ++x) {
        const std::size_t i = a.index(x, y);
        covered += a.primitive[i] != Frame::no_primitive;
        if (a.primitive[i] == b.primitive[i]) continue;
        ++differ;
        away_from_edges += !on_an_edge(b, x, y);
      }
    }
    EXPECT_GT(covered, std::size_t(a.width * a.height) / 2);
    EXPECT_EQ(away_from_edges, 0u);
    EXPECT_LT(differ, std::size_t(a.width * a.height) / 1000);  // under 0.1%
  }
}

TEST(CpuRay, BothIntersectionMethodsDrawTheSamePicture) {
  const Scene scene = load_scene("cornell");
  RenderRequest r = with_rules(scene, "notes", cpu_ray_capabilities());
  r.rules.intersect = Intersect::notes;
  const Frame notes = render_cpu_ray(scene, r);
  r.rules.intersect = Intersect::moller_trumbore;
  const Frame mt = render_cpu_ray(scene, r);
  std::size_t differ = 0;
  for (std::size_t i = 0; i < notes.primitive.size(); ++i)
    differ += notes.primitive[i] != mt.primitive[i];
  EXPECT_LE(differ, 4u);  // only a ray through a shared edge may choose differently
}

TEST(CpuRay, HardShadowsLeaveOnlyAmbientUnderTheCard) {
  const Scene scene = card_over_floor();
  RenderRequest r = card_request();
  // The card spans |x| <= 0.5 five units from the camera: 0.5 / (1 + 5) of the plane, 5.3
  // pixels either side of the centre. Its shadow on the floor spans |x| <= 0.75 (the card at
  // y = 1 seen from the light at y = 3), six units away: 0.75 / 7, 6.9 pixels. Pixel (38, 32)
  // is the floor in the shadow just outside the card's image; (32, 3) the floor far outside.
  const Frame lit = render_cpu_ray(scene, r);
  r.shadows.enabled = true;
  const Frame shadowed = render_cpu_ray(scene, r);
  const std::size_t in_shadow = shadowed.index(38, 32), far_away = shadowed.index(32, 3);
  EXPECT_EQ(shadowed.primitive[in_shadow], lit.primitive[in_shadow]);
  EXPECT_LT(shadowed.primitive[in_shadow], 2u);  // the floor (triangles 0 and 1)
  // In shadow: the ambient floor alone, 0.2 of white: 51 after truncation.
  EXPECT_EQ(shadowed.colour[in_shadow].r, 51);
  EXPECT_GT(lit.colour[in_shadow].r, 200);
  EXPECT_EQ(shadowed.colour[far_away], lit.colour[far_away]);
}

TEST(CpuRay, SoftShadowsAreSeededAndSoftenTheEdge) {
  const Scene scene = card_over_floor();
  RenderRequest r = card_request();
  r.shadows.enabled = true;
  const Frame hard = render_cpu_ray(scene, r);
  r.shadows.samples = 64;
  r.shadows.light_radius = 0.5f;
  const Frame soft = render_cpu_ray(scene, r);
  const Frame again = render_cpu_ray(scene, r);
  EXPECT_EQ(soft.colour, again.colour);  // the same picture every run
  // Around the shadow's edge the soft light is partly hidden: lighter than the hard shadow
  // inside it, darker than full light outside it, and never darker than the ambient floor.
  std::size_t penumbra = 0;
  for (std::size_t i = 0; i < soft.colour.size(); ++i) {
    const int s = soft.colour[i].r, h = hard.colour[i].r;
    if (soft.primitive[i] >= 2u) continue;  // the floor only
    EXPECT_GE(s, 51);
    penumbra += std::abs(s - h) > 5;
  }
  EXPECT_GT(penumbra, 20u);
}

TEST(CpuRay, DrawsTheSamePictureOnAnyNumberOfThreads) {
  // Each thread keeps its own triangles' lighting and traces its own blocks' shadow rays: the
  // frame must not depend on which thread drew which tile.
  const Scene scene = load_scene("cornell");
  for (const char* rules : {"notes", "gl,faces=cull-back"})
    for (Shading shading : {Shading::flat, Shading::gouraud, Shading::phong})
      for (int samples : {-1, 0, 3}) {
        SCOPED_TRACE(testing::Message()
                     << rules << " shading " << int(shading) << " samples " << samples);
        RenderRequest r = with_rules(scene, rules, cpu_ray_capabilities());
        r.width = 96, r.height = 80;  // not whole tiles
        r.shading = shading;
        r.shadows.enabled = samples >= 0;
        r.shadows.samples = std::max(samples, 0);
        const Frame one = test::render_once(make_cpu_ray_renderer(1), scene, r);
        const Frame three = test::render_once(make_cpu_ray_renderer(3), scene, r);
        EXPECT_EQ(one.colour, three.colour);
        EXPECT_EQ(one.depth, three.depth);
        EXPECT_EQ(one.primitive, three.primitive);
      }
}

TEST(CpuRay, RefusesWireframeAndKeepsItsOwnCoverage) {
  const Scene scene = card_over_floor();
  RenderRequest r = card_request();
  r.wireframe = true;
  EXPECT_THROW(render_cpu_ray(scene, r), InputError);
  const RuleRequest rules = fit_rules("notes", cpu_ray_capabilities());
  EXPECT_EQ(rules.rules.coverage, Coverage::pixel_centre);
  ASSERT_FALSE(rules.kept.empty());
  EXPECT_NE(rules.kept[0].find("coverage=pixel-centre"), std::string::npos);
}

TEST(CpuRay, NearRuleCullsOrClipsATriangleThroughTheCameraPlane) {
  // One corner behind the camera (z = +1), two in front: the notes cull it, GL clips it at the
  // near plane and draws the rest; cpu-ray's rays start at that plane and see what cpu-raster
  // draws, away from the edges.
  Scene scene;
  Mesh mesh;
  mesh.positions = {{-1, -1, -2}, {1, -1, -2}, {0, 1, 1}};
  mesh.triangles.push_back({{Corner{0}, Corner{1}, Corner{2}}, -1});
  scene.meshes.push_back(mesh);
  scene.instances.push_back({0, glm::mat4(1.0f)});
  scene.lights.push_back({{0, 0, 0}, glm::vec3(1.0f), 1.0f});
  scene.camera.position = {0, 0, 0};
  scene.camera.focal_length = 1.0f;
  scene.camera.plane_height = 1.0f;
  RenderRequest r;
  r.shading = Shading::flat;
  r.width = r.height = 64;
  r.rules = fit_rules("gl", cpu_ray_capabilities()).rules;
  r.rules.near_plane = NearPlane::cull;
  const Frame culled = render_cpu_ray(scene, r);
  for (std::uint32_t id : culled.primitive) EXPECT_EQ(id, Frame::no_primitive);
  r.rules.near_plane = NearPlane::clip;
  const Frame ray = render_cpu_ray(scene, r);
  RenderRequest raster_request = r;
  raster_request.rules = fit_rules("gl", cpu_raster_capabilities()).rules;
  const Frame raster = render_cpu_raster(scene, raster_request);
  std::size_t drawn = 0, away_from_edges = 0;
  for (int y = 0; y < ray.height; ++y) {
    for (int x = 0; x < ray.width; ++x) {
      const std::size_t i = ray.index(x, y);
      drawn += ray.primitive[i] == 0u;
      away_from_edges += ray.primitive[i] != raster.primitive[i] && !on_an_edge(raster, x, y);
    }
  }
  EXPECT_GT(drawn, 200u);
  EXPECT_EQ(away_from_edges, 0u);
}
