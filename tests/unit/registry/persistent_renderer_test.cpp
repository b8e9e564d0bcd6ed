// Renderers persist: one renderer draws many frames, setting up once what does not change, and
// every frame equals the one a fresh renderer (the one-shot CLI's) draws for the same request.
#include <gtest/gtest.h>

#include <cmath>

#include "expect_frames.h"
#include "registry/registry.h"
#include "render_once.h"
#include "scene/camera.h"
#include "scene/scene_file.h"

using namespace pipediff;

namespace {

using test::expect_same_frame;

std::size_t pixels_differing(const Frame& a, const Frame& b) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < a.colour.size(); ++i) n += !(a.colour[i] == b.colour[i]);
  return n;
}

// The point the Cornell box's camera looks at, to orbit about (notes 2's orbit).
const glm::vec3 cornell_centre(0.278f, 0.273f, 0.2795f);

}  // namespace

TEST(PersistentRenderer, GlShaderSetsUpOnceForTwentyFramesOfAMovingCamera) {
  Scene scene = load_scene("cornell");
  RenderRequest request = request_from_scene(scene);
  request.rules = fit_rules("gl", find_pipeline("gl-shader")).rules;
  const std::unique_ptr<Renderer> renderer = create_renderer("gl-shader");
  renderer->load(scene);
  Frame previous;
  for (int frame = 0; frame < 20; ++frame) {
    orbit(scene.camera, cornell_centre, 0.05f);  // 20 frames, 1 radian about the box
    const Frame persistent = renderer->render(request);
    const Frame fresh = test::render_once(create_renderer("gl-shader"), scene, request);
    expect_same_frame(persistent, fresh, "frame " + std::to_string(frame));
    if (frame > 0) {
      EXPECT_GT(pixels_differing(persistent, previous), 1000u) << "the camera did not move";
    }
    previous = persistent;
  }
  const SetupCounts& counts = renderer->setup_counts();
  EXPECT_EQ(counts.frames, 20);
  EXPECT_EQ(counts.scene_loads, 1);
  EXPECT_EQ(counts.contexts, 1);
  EXPECT_EQ(counts.programs, 1);
  EXPECT_EQ(counts.geometry_builds, 1);
  EXPECT_EQ(counts.framebuffers, 1);
  EXPECT_EQ(counts.texture_uploads, 0);  // the plain box has none
}

TEST(PersistentRenderer, EachPipelineKeepsWhatDoesNotChangeAndRedoesWhatDoes) {
  Scene scene = load_scene("cornell-textured");
  for (const char* name : {"cpu-raster", "cpu-ray", "gl-shader", "gl-fixed"}) {
    const PipelineCapabilities& pipeline = find_pipeline(name);
    const std::unique_ptr<Renderer> renderer = create_renderer(name);
    renderer->load(scene);
    RenderRequest request = request_from_scene(scene);
    request.shading = Shading::gouraud;
    request.width = request.height = 128;
    request.rules = fit_rules("gl", pipeline).rules;
    std::vector<RenderRequest> requests;
    for (int k = 0; k < 3; ++k) requests.push_back(request);  // the same thrice
    RenderRequest other_rules = test::fitted(request, pipeline);
    other_rules.rules.specular = Specular::reflected_ray;  // not for gl-fixed: fitted away
    other_rules.rules.texture = TextureFilter::gl_bilinear;
    requests.push_back(test::fitted(other_rules, pipeline));
    RenderRequest other_size = request;
    other_size.width = 96;
    requests.push_back(other_size);
    requests.push_back(request);
    for (const RenderRequest& r : requests) {
      const Frame persistent = renderer->render(r);
      expect_same_frame(persistent, test::render_once(create_renderer(name), scene, r), name);
    }
    const SetupCounts& counts = renderer->setup_counts();
    EXPECT_EQ(counts.frames, 6) << name;
    if (!pipeline.gl_context) {
      EXPECT_EQ(counts.geometry_builds, 1) << name;  // the BVH, or the world-space meshes
    }
    if (!pipeline.gl_context) continue;
    EXPECT_EQ(counts.contexts, 1) << name;
    EXPECT_EQ(counts.geometry_builds, 1) << name;
    EXPECT_EQ(counts.texture_uploads, 2) << name;  // the two textures, once each
    EXPECT_EQ(counts.framebuffers, 3) << name;     // 128, 96, then 128 again
    if (std::string(name) == "gl-shader") {
      EXPECT_EQ(counts.programs, 2) << name;
    }
  }
}

TEST(PersistentRenderer, TheNearRuleRebuildsGeometryOnlyWhenTheCulledTrianglesChange) {
  // Walk the camera into the box under near=cull: in front of the box nothing is behind it; past
  // the blocks (0.5 and 0.52 of the box's 0.56 depth) the walls and blocks reach behind it and
  // are dropped, so the geometry (GL) and the BVH (cpu-ray) change once.
  Scene scene = load_scene("cornell");
  for (const char* name : {"cpu-ray", "gl-shader", "gl-fixed"}) {
    const std::unique_ptr<Renderer> renderer = create_renderer(name);
    Scene moving = scene;
    renderer->load(moving);  // the camera moves in this copy
    RenderRequest request = request_from_scene(scene);
    request.shading = Shading::flat;
    request.width = request.height = 96;
    request.rules = fit_rules("gl,near=cull", find_pipeline(name)).rules;
    for (float z : {-0.8f, -0.7f, 0.5f, 0.52f}) {
      moving.camera.position.z = z;
      const Frame persistent = renderer->render(request);
      expect_same_frame(persistent, test::render_once(create_renderer(name), moving, request),
                        std::string(name) + " at z " + std::to_string(z));
    }
    // Outside the box twice (nothing culled), then inside twice (the same triangles culled).
    EXPECT_EQ(renderer->setup_counts().geometry_builds, 2) << name;
  }
}

TEST(PersistentRenderer, RenderersSharingContextsAndPlatformsInterleave) {
  // gl-shader and gl-fixed on EGL and OSMesa, each with its own scene, rendered in turn: each
  // makes its own context current (libOSMesa and EGL share Mesa's current context) and sets
  // every state it draws with.
  const Scene cornell = load_scene("cornell"), textured = load_scene("cornell-textured"),
              sphere = load_scene("sphere");
  struct Side {
    const char* pipeline;
    const char* context;
    const Scene* scene;
    std::unique_ptr<Renderer> renderer;
  };
  Side sides[] = {{"gl-shader", "egl", &cornell, nullptr},
                  {"gl-fixed", "egl", &textured, nullptr},
                  {"gl-shader", "osmesa", &sphere, nullptr},
                  {"gl-shader", "egl", &textured, nullptr},
                  {"gl-fixed", "osmesa", &cornell, nullptr}};
  for (Side& side : sides) {
    side.renderer = create_renderer(side.pipeline, {side.context});
    side.renderer->load(*side.scene);
  }
  const char* specs[] = {"gl", "notes", "gl,faces=cull-back"};
  for (int round = 0; round < 3; ++round) {
    for (Side& side : sides) {
      RenderRequest request = request_from_scene(*side.scene);
      request.shading = round == 1 ? Shading::flat : Shading::gouraud;
      request.width = 64 + 16 * round;
      request.height = 64;
      request.rules = fit_rules(specs[round], find_pipeline(side.pipeline)).rules;
      const Frame persistent = side.renderer->render(request);
      const Frame fresh =
          test::render_once(create_renderer(side.pipeline, {side.context}), *side.scene, request);
      expect_same_frame(
          persistent, fresh,
          std::string(side.pipeline) + " on " + side.context + ", round " + std::to_string(round));
    }
  }
  // One context per platform and profile, shared by the two gl-shader renderers on EGL.
  EXPECT_EQ(sides[0].renderer->setup_counts().contexts, 1);
  EXPECT_EQ(sides[3].renderer->setup_counts().contexts, 1);
}
