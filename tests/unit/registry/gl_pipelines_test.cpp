// The OpenGL pipelines against cpu-raster on the built-in scenes, on both contexts (Mesa's
// llvmpipe in CI): the same triangle wins almost every pixel, each rule gl-shader honours has
// the effect the CPU side's choice has, and gl-fixed refuses what it cannot express.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>
#include <random>
#include <set>
#include <vector>

#include "base/error.h"
#include "base/warnings.h"
#include "compare/compare.h"
#include "platform/framebuffer.h"
#include "platform/gl_context.h"
#include "registry/registry.h"
#include "render_with.h"
#include "scene/camera.h"
#include "scene/scene_file.h"

using namespace pipediff;

namespace {

using test::render_with;

struct Case {
  const char* pipeline;
  const char* context;
  Shading shading;
};

std::string name_of(const Case& c) {
  const char* shading[] = {"flat", "gouraud", "phong"};
  return std::string(c.pipeline) + "/" + c.context + "/" + shading[int(c.shading)];
}

double fraction_same_primitive(const Frame& a, const Frame& b) {
  std::size_t same = 0;
  for (std::size_t i = 0; i < a.primitive.size(); ++i) same += a.primitive[i] == b.primitive[i];
  return double(same) / double(a.primitive.size());
}

double mean_abs_difference(const Frame& a, const Frame& b) {
  double sum = 0;
  for (std::size_t i = 0; i < a.colour.size(); ++i) {
    sum += std::abs(a.colour[i].r - b.colour[i].r) + std::abs(a.colour[i].g - b.colour[i].g) +
           std::abs(a.colour[i].b - b.colour[i].b);
  }
  return sum / (3.0 * double(a.colour.size()));
}

std::size_t pixels_differing(const Frame& a, const Frame& b) {
  std::size_t count = 0;
  for (std::size_t i = 0; i < a.colour.size(); ++i) count += !(a.colour[i] == b.colour[i]);
  return count;
}

// The rules `gl` follows, as far as cpu-raster can follow them too.
PipelineRules cpu_rules_like(const PipelineRules& gl) {
  PipelineRules cpu = notes_rules();
  const RuleSupport& cpu_raster = find_pipeline("cpu-raster").rules;
  for (const RuleDescriptor& rule : rule_descriptors()) {
    if (cpu_raster.follows(rule.id, rule.get(gl))) rule.set(cpu, rule.get(gl));
  }
  return cpu;
}

// The fraction of pixels whose triangle in `b` also wins a pixel within one pixel in `a`: the
// edges may move by a pixel between coverage rules, nothing else may.
double fraction_same_primitive_nearby(const Frame& a, const Frame& b) {
  std::size_t same = 0;
  for (int y = 0; y < a.height; ++y) {
    for (int x = 0; x < a.width; ++x) {
      const std::uint32_t wanted = b.primitive[b.index(x, y)];
      bool found = false;
      for (int dy = -1; dy <= 1 && !found; ++dy)
        for (int dx = -1; dx <= 1 && !found; ++dx) {
          const int nx = x + dx, ny = y + dy;
          found = nx >= 0 && ny >= 0 && nx < a.width && ny < a.height &&
                  a.primitive[a.index(nx, ny)] == wanted;
        }
      same += found;
    }
  }
  return double(same) / double(a.primitive.size());
}

}  // namespace

TEST(GlPipelines, EveryPipelineAndContextDrawsCornellOnTheSameTriangles) {
  const Scene scene = load_scene("cornell");
  std::vector<Case> cases;
  for (const char* context : {"egl", "osmesa"}) {
    for (Shading s : {Shading::flat, Shading::gouraud, Shading::phong}) {
      cases.push_back({"gl-shader", context, s});
      if (find_pipeline("gl-fixed").can_shade(s)) cases.push_back({"gl-fixed", context, s});
    }
  }
  for (const Case& c : cases) {
    RenderRequest request = request_from_scene(scene);
    request.shading = c.shading;
    const Frame notes = render_with("cpu-raster", scene, request);
    request.rules = fit_rules("notes", find_pipeline(c.pipeline)).rules;
    const Frame gl = render_with(c.pipeline, scene, request, c.context);
    request.rules = cpu_rules_like(request.rules);  // GL's coverage rule included
    const Frame cpu = render_with("cpu-raster", scene, request);
    ASSERT_EQ(gl.colour.size(), cpu.colour.size());
    EXPECT_FALSE(gl.device.renderer.empty());
    // With the rules GL follows, cpu-raster fills the same pixels with the same triangles.
    const double same = fraction_same_primitive(cpu, gl);
    EXPECT_GE(same, 0.99) << name_of(c) << " on " << gl.device.renderer;
    // Against the notes' rakes, which fill both triangles' pixels on a shared edge where GL
    // fills one, every edge can cost a pixel; within one pixel the triangles agree.
    const double same_as_notes = fraction_same_primitive(notes, gl);
    const double nearby = fraction_same_primitive_nearby(notes, gl);
    EXPECT_GE(nearby, 0.999) << name_of(c) << " on " << gl.device.renderer;
    // The same picture to a person: a small mean difference per channel (0-255).
    EXPECT_LT(mean_abs_difference(cpu, gl), 6.0) << name_of(c);
    std::printf(
        "%-24s same triangle %.4f (notes' rakes: %.4f, within a pixel %.5f), mean |difference| "
        "%.3f\n",
        name_of(c).c_str(), same, same_as_notes, nearby, mean_abs_difference(cpu, gl));
  }
}

TEST(GlPipelines, TheDepthBufferHasTwentyFourBits) {
  for (const char* platform : {"egl", "osmesa"}) {
    const auto context = create_gl_context(platform, GlProfile::core_33);
    const Framebuffer target(context->gl(), 16, 16, GL_RGBA8UI, true);
    EXPECT_EQ(target.depth_bits(), 24) << platform;
    EXPECT_NE(context->device().version.find("Mesa"), std::string::npos)
        << context->device().version;
  }
}

TEST(GlPipelines, AffineAndPerspectiveInterpolationDifferAndEachMatchesTheCpuSide) {
  // The textured Cornell box seen from its published camera: the floor's checkerboard slants
  // away, where affine and perspective-correct texture lookups part.
  const Scene scene = load_scene("cornell-textured");
  RenderRequest request = request_from_scene(scene);
  request.shading = Shading::flat;
  request.rules.coverage = Coverage::pixel_centre;  // GL's, so only the interpolation differs
  const Frame cpu_affine = render_with("cpu-raster", scene, request);
  const Frame gl_affine = render_with("gl-shader", scene, request);
  request.rules.interpolation = Interpolation::perspective;
  const Frame cpu_perspective = render_with("cpu-raster", scene, request);
  const Frame gl_perspective = render_with("gl-shader", scene, request);
  EXPECT_GT(pixels_differing(gl_affine, gl_perspective), 5000u);
  EXPECT_GT(pixels_differing(cpu_affine, cpu_perspective), 5000u);
  // Each GL picture is far nearer the CPU picture of the same choice than of the other.
  EXPECT_LT(mean_abs_difference(cpu_affine, gl_affine), 0.2);
  EXPECT_LT(mean_abs_difference(cpu_perspective, gl_perspective), 0.2);
  EXPECT_GT(mean_abs_difference(cpu_affine, gl_perspective), 1.0);
}

TEST(GlPipelines, EachLightingRuleHasTheSameEffectOnBothSides) {
  // For each lighting rule value, gl-shader and cpu-raster (Phong, on the glossy sphere) both
  // take it: the GL picture changes, and stays close to the CPU one.
  const Scene scene = load_scene("sphere");
  RenderRequest request = request_from_scene(scene);
  request.rules = fit_rules("notes", find_pipeline("gl-shader")).rules;
  const Frame gl_notes = render_with("gl-shader", scene, request);
  for (const std::string rule : {"specular=half-vector", "falloff=gl", "ambient=add"}) {
    request.rules = fit_rules("notes," + rule, find_pipeline("cpu-raster")).rules;
    const Frame cpu = render_with("cpu-raster", scene, request);
    request.rules = fit_rules("notes," + rule, find_pipeline("gl-shader")).rules;
    const Frame gl = render_with("gl-shader", scene, request);
    EXPECT_GT(pixels_differing(gl, gl_notes), 1000u) << rule << " changes nothing";
    EXPECT_LT(mean_abs_difference(gl, cpu), 3.0) << rule;
  }
}

TEST(GlPipelines, FlatShadingLightsTheCentroidOrTheProvokingVertexOnBothSides) {
  // GL_FLAT takes the last vertex's lit colour; the notes light the face once, here at its
  // centroid. On the Cornell box's big walls near the lamp the two differ widely.
  const Scene scene = load_scene("cornell");
  RenderRequest request = request_from_scene(scene);
  request.shading = Shading::flat;
  request.rules.coverage = Coverage::pixel_centre;
  const Frame cpu_centroid = render_with("cpu-raster", scene, request);
  const Frame gl_centroid = render_with("gl-shader", scene, request);
  request.rules.flat = FlatPoint::provoking_vertex;
  const Frame cpu_vertex = render_with("cpu-raster", scene, request);
  const Frame gl_vertex = render_with("gl-shader", scene, request);
  EXPECT_GT(mean_abs_difference(cpu_centroid, cpu_vertex), 10.0);
  EXPECT_LT(mean_abs_difference(cpu_centroid, gl_centroid), 0.5);
  EXPECT_LT(mean_abs_difference(cpu_vertex, gl_vertex), 0.5);
}

TEST(GlPipelines, TextureLookups) {
  // The notes' nearest lookup, floor(uv * size), is GL's GL_NEAREST: the same texels. Bilinear
  // filtering blends them.
  const Scene scene = load_scene("cornell-textured");
  RenderRequest request = request_from_scene(scene);
  request.shading = Shading::flat;
  request.rules = fit_rules("notes", find_pipeline("gl-shader")).rules;
  const Frame notes = render_with("gl-shader", scene, request);
  request.rules.texture = TextureFilter::gl_nearest;
  const Frame nearest = render_with("gl-shader", scene, request);
  request.rules.texture = TextureFilter::gl_bilinear;
  const Frame bilinear = render_with("gl-shader", scene, request);
  EXPECT_LT(pixels_differing(notes, nearest), notes.colour.size() / 1000);
  EXPECT_GT(pixels_differing(nearest, bilinear), 5000u);
}

TEST(GlPipelines, GlFixedRefusesWhatFixedFunctionCannotExpress) {
  const Scene scene = load_scene("cornell");
  RenderRequest request = request_from_scene(scene);
  request.shading = Shading::phong;
  EXPECT_THROW(render_with("gl-fixed", scene, request), InputError);
  for (const char* rule :
       {"specular=reflected", "ambient=floor", "interpolation=affine", "colour=clamp-truncate"}) {
    EXPECT_THROW(fit_rules(rule, find_pipeline("gl-fixed")), InputError) << rule;
  }
  // The notes' preset goes as far as fixed function can, and says what it kept.
  const RuleRequest kept = fit_rules("notes", find_pipeline("gl-fixed"));
  EXPECT_EQ(kept.rules.specular, Specular::half_vector);
  EXPECT_EQ(kept.rules.falloff, Falloff::inverse_square);  // expressible: kq = 4 pi / S
  EXPECT_FALSE(kept.kept.empty());
}

TEST(GlPipelines, FaultsNameWhatFailedAndWhatToTry) {
  try {
    create_gl_context("vulkan", GlProfile::core_33);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("use egl or osmesa"), std::string::npos) << e.what();
  }
  setenv("PIPEDIFF_OSMESA_LIBRARY", "/nonexistent/libOSMesa.so.8", 1);
  try {
    create_gl_context("osmesa", GlProfile::core_33);
    ADD_FAILURE() << "an unloadable libOSMesa gave a context";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/libOSMesa.so.8"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("try --context egl"), std::string::npos) << e.what();
  }
  unsetenv("PIPEDIFF_OSMESA_LIBRARY");
}

namespace {

// A camera at the origin looking down -z, one light at the eye, and a triangle from `corners`.
Scene one_triangle(std::array<glm::vec3, 3> corners) {
  Scene scene;
  scene.camera.position = {0, 0, 0};
  scene.camera.orientation = glm::mat3(1.0f);
  scene.camera.focal_length = 1.0f;
  scene.camera.plane_height = 1.0f;
  scene.settings.ambient = 0.2f;
  scene.lights.push_back({{0, 0, 0}, glm::vec3(1.0f), 12.0f, gl_attenuation_for(12.0f)});
  Mesh mesh;
  mesh.positions = {corners[0], corners[1], corners[2]};
  mesh.triangles.push_back({{Corner{0}, Corner{1}, Corner{2}}, -1});
  scene.meshes.push_back(mesh);
  scene.instances.push_back({0, glm::mat4(1.0f)});
  return scene;
}

// one_triangle's camera and light with `count` triangles from `next` instead of its own.
Scene scene_of_triangles(int count, const std::function<std::array<glm::vec3, 3>()>& next) {
  Scene scene = one_triangle({glm::vec3(-1, -1, -3), glm::vec3(1, -1, -3), glm::vec3(0, 1, -3)});
  Mesh& mesh = scene.meshes[0];
  mesh.positions.clear();
  mesh.triangles.clear();
  for (int i = 0; i < count; ++i) {
    const int first = int(mesh.positions.size());
    for (const glm::vec3& corner : next()) mesh.positions.push_back(corner);
    mesh.triangles.push_back({{Corner{first}, Corner{first + 1}, Corner{first + 2}}, -1});
  }
  return scene;
}

// Every pixel of cpu-raster's frame `cpu` is the same primitive's (or the background) on both GL
// pipelines.
void expect_the_same_primitives(const Frame& cpu, const Scene& scene,
                                const RenderRequest& request) {
  for (const char* pipeline : {"gl-shader", "gl-fixed"}) {
    const Frame gl = render_with(pipeline, scene, request);
    std::size_t other_primitive = 0;
    for (std::size_t i = 0; i < cpu.primitive.size(); ++i)
      other_primitive += cpu.primitive[i] != gl.primitive[i];
    EXPECT_EQ(other_primitive, 0u) << pipeline;
  }
}

// The scene's first triangle in `material`, a new one.
void paint_first_triangle(Scene& scene, const Material& material) {
  scene.materials.push_back(material);
  scene.meshes[0].triangles[0].material = int(scene.materials.size()) - 1;
}

std::size_t covered(const Frame& f) {
  std::size_t n = 0;
  for (std::uint32_t id : f.primitive) n += id != Frame::no_primitive;
  return n;
}

}  // namespace

TEST(GlPipelines, NearFacesAndColourRulesHaveTheirEffectOnBothSides) {
  RenderRequest request;
  request.width = request.height = 64;
  request.shading = Shading::gouraud;
  request.rules = gl_rules();
  request.rules.lines = Lines::gl;

  // near: a triangle reaching behind the camera is culled by the notes, clipped by GL.
  const Scene crossing =
      one_triangle({glm::vec3(-1, -1, -2), glm::vec3(1, -1, -2), glm::vec3(0, 1, 1)});
  for (NearPlane near : {NearPlane::cull, NearPlane::clip}) {
    request.rules.near_plane = near;
    const Frame gl = render_with("gl-shader", crossing, request),
                cpu = render_with("cpu-raster", crossing, request);
    EXPECT_EQ(covered(gl) > 0, near == NearPlane::clip);
    EXPECT_GE(fraction_same_primitive(cpu, gl), 0.99) << int(near);
  }
  request.rules.near_plane = NearPlane::clip;

  // faces: a triangle wound clockwise as the camera sees it is a back face.
  const Scene back =
      one_triangle({glm::vec3(-1, -1, -3), glm::vec3(0, 1, -3), glm::vec3(1, -1, -3)});
  for (Faces faces : {Faces::all, Faces::cull_back}) {
    request.rules.faces = faces;
    const Frame gl = render_with("gl-shader", back, request),
                cpu = render_with("cpu-raster", back, request);
    EXPECT_EQ(covered(gl) > 0, faces == Faces::all);
    EXPECT_EQ(covered(cpu) > 0, faces == Faces::all);
  }
  request.rules.faces = Faces::all;

  // Ties: edges exactly through pixel centres (the box's 64 pixels per unit at depth 3 put
  // x = +-1 and y = +-1 on centres 16 and 48, x = 0 on centre 32). Each centre on a shared
  // edge goes to one triangle, and to the same one as in llvmpipe.
  for (const auto& corners :
       {std::array<glm::vec3, 3>{glm::vec3(0, -1, -3), glm::vec3(1, -1, -3), glm::vec3(0, 1, -3)},
        std::array<glm::vec3, 3>{glm::vec3(-1, -1, -3), glm::vec3(0, -1, -3), glm::vec3(0, 1, -3)},
        std::array<glm::vec3, 3>{glm::vec3(-1, 1, -3), glm::vec3(-1, -1, -3),
                                 glm::vec3(1, 1, -3)}}) {
    const Scene tie = one_triangle(corners);
    const CompareResult r = compare(render_with("cpu-raster", tie, request),
                                    render_with("gl-shader", tie, request), ComparePolicy{});
    EXPECT_EQ(r.causes->coverage, 0u) << corners[0].x << "," << corners[0].y;
  }

  // colour: truncation against rounding to even moves about half the channels by one step.
  const Scene front =
      one_triangle({glm::vec3(-1, -1, -3), glm::vec3(1, -1, -3), glm::vec3(0, 1, -3)});
  Frame previous_gl;
  for (ColourOut colour : {ColourOut::clamp_truncate, ColourOut::clamp_round_even}) {
    request.rules.colour_out = colour;
    const Frame gl = render_with("gl-shader", front, request),
                cpu = render_with("cpu-raster", front, request);
    const CompareResult r = compare(cpu, gl, ComparePolicy{});
    EXPECT_LE(r.max_abs_overall, 1)
        << int(colour) << " " << r.pixels_differing << " " << r.causes->coverage;
    if (!previous_gl.colour.empty()) {
      EXPECT_GT(pixels_differing(previous_gl, gl), 50u);
    }
    previous_gl = gl;
  }
}

TEST(GlPipelines, FlatShadingTakesOneColourAFaceFromTheVertexItLights) {
  // Colours per vertex: red-orange on the last (provoking) corner, pure green and blue on the
  // others. GL_FLAT takes every value from the last vertex, so the whole face is the lit colour
  // of (1, 0.5, 0.25): no green or blue from the other corners may leak in. The notes' flat
  // rule lights the centroid and colours it with the corners' mean, (1, 1.5, 1.25) / 3. White
  // light, Ks 0: each pixel is the base colour times one light level, so its channels keep the
  // base's ratios (to the rounding of 8 bits).
  Scene scene = one_triangle({glm::vec3(-1, -1, -3), glm::vec3(1, -1, -3), glm::vec3(0, 1, -3)});
  scene.meshes[0].colours = {{0, 1, 0}, {0, 0, 1}, {1, 0.5f, 0.25f}};
  scene.settings.ambient = 0.0f;
  scene.lights[0].strength = 400.0f;  // about 0.6 of full light on the face, under either falloff
  scene.lights[0].attenuation = gl_attenuation_for(400.0f);
  RenderRequest request;
  request.width = request.height = 64;
  request.shading = Shading::flat;
  request.rules = gl_rules();

  auto one_colour = [](const Frame& f) {
    std::set<std::uint32_t> colours;
    for (std::size_t i = 0; i < f.colour.size(); ++i) {
      if (f.primitive[i] == Frame::no_primitive) continue;
      const Rgba8 c = f.colour[i];
      colours.insert(std::uint32_t(c.r) << 16 | std::uint32_t(c.g) << 8 | c.b);
    }
    EXPECT_EQ(colours.size(), 1u);
    const std::uint32_t c = colours.empty() ? 0 : *colours.begin();
    return glm::vec3(float(c >> 16), float(c >> 8 & 255), float(c & 255));
  };
  auto expect_ratios = [](glm::vec3 colour, glm::vec3 base, const char* what) {
    const glm::vec3 expected = base / base.x * colour.x;  // scaled to the red channel
    for (int k = 1; k < 3; ++k)
      EXPECT_NEAR(colour[k], expected[k], 1.01f) << what << " channel " << k;
  };

  for (const char* pipeline : {"cpu-raster", "gl-shader", "gl-fixed"}) {
    const glm::vec3 colour = one_colour(render_with(pipeline, scene, request));
    EXPECT_GT(colour.x, 100.0f) << pipeline;
    expect_ratios(colour, {1.0f, 0.5f, 0.25f}, pipeline);
  }
  request.rules.flat = FlatPoint::centroid;
  for (const char* pipeline : {"cpu-raster", "gl-shader"}) {
    const glm::vec3 colour = one_colour(render_with(pipeline, scene, request));
    expect_ratios(colour, glm::vec3(1.0f, 1.5f, 1.25f) / 3.0f, pipeline);
  }
}

TEST(GlPipelines, AShininessOfZeroLightsTheHighlightFullyOnEverySide) {
  // MTL files often say `Ns 0` (assimp-testmodels' box_mat_with_spaces, regr01). The highlight
  // is then 1 wherever the surface faces it: Ks times the light. Mesa's fixed function takes a
  // shortcut for a shininess of 0 that would make it (N.L)^(N.L) (gl_fixed.cpp).
  Scene scene = one_triangle({glm::vec3(-1, -1, -3), glm::vec3(1, -1, -3), glm::vec3(0, 1, -3)});
  scene.settings.ambient = 0.0f;
  scene.lights[0].position = {0.5f, 0.5f, 0.0f};  // off the axis: N.L varies across the face
  scene.lights[0].strength = 400.0f;
  scene.lights[0].attenuation = gl_attenuation_for(400.0f);
  Material material;
  material.diffuse = glm::vec3(0.2f);
  material.specular = glm::vec3(0.6f);
  material.shininess = 0.0f;
  paint_first_triangle(scene, material);
  RenderRequest request;
  request.width = request.height = 64;
  request.rules = gl_rules();
  for (Shading shading : {Shading::flat, Shading::gouraud}) {
    request.shading = shading;
    const Frame cpu = render_with("cpu-raster", scene, request);
    for (const char* pipeline : {"gl-fixed", "gl-shader"}) {
      const CompareResult r = compare(cpu, render_with(pipeline, scene, request), ComparePolicy{});
      EXPECT_LE(r.max_abs_overall, 1) << pipeline << " " << int(shading);
    }
    // The highlight is there: without Ks the face is darker by Ks times the light.
    scene.materials[0].specular = glm::vec3(0.0f);
    const Frame matte = render_with("cpu-raster", scene, request);
    scene.materials[0].specular = glm::vec3(0.6f);
    EXPECT_GT(mean_abs_difference(cpu, matte), 5.0) << int(shading);
  }
}

TEST(GlPipelines, ObjLinesAndPointsAreDrawnUnlitOnEverySide) {
  // An OBJ's `l` and `p` elements (assimp-testmodels' testmixed): drawn in the default
  // material's colour times the vertex colours, unlit, with the ids after every triangle's, as
  // cpu-raster draws them; GL draws them as GL_LINES and GL_POINTS.
  Scene scene = one_triangle({glm::vec3(-1, -1, -3), glm::vec3(1, -1, -3), glm::vec3(0, 1, -3)});
  Mesh& mesh = scene.meshes[0];
  mesh.positions.insert(
      mesh.positions.end(),
      {{-1.2f, 0.8f, -2.5f}, {1.1f, -0.9f, -2.0f}, {0.7f, 0.7f, -2.2f}, {-0.6f, -0.3f, -2.1f}});
  mesh.colours = {glm::vec3(1), glm::vec3(1), glm::vec3(1), {1, 0, 0},
                  {0, 0, 1},    {0, 1, 0},    {1, 1, 0}};
  mesh.lines = {{3, 4}};
  mesh.points = {5, 6};
  RenderRequest request;
  request.width = request.height = 96;
  request.shading = Shading::gouraud;
  request.rules = gl_rules();
  const Frame cpu = render_with("cpu-raster", scene, request);
  std::map<std::uint32_t, std::size_t> drawn;  // pixels of each primitive
  for (std::uint32_t id : cpu.primitive) ++drawn[id];
  EXPECT_GT(drawn[1], 60u);  // the line, across the picture, in front of the triangle
  // Each point is a square of the fitted size: at 96x96, 96 / 128 rounds to 1, and it is at
  // least 2 pixels across.
  EXPECT_EQ(drawn[2], 4u);
  EXPECT_EQ(drawn[3], 4u);
  for (const char* pipeline : {"gl-shader", "gl-fixed"}) {
    const CompareResult r = compare(cpu, render_with(pipeline, scene, request), ComparePolicy{});
    EXPECT_EQ(r.causes->coverage, 0u) << pipeline;
    EXPECT_EQ(r.causes->visibility, 0u) << pipeline;
    EXPECT_LE(r.max_abs_overall, 1) << pipeline;
  }
}

// `count` points (seeded) spread over the image and past its edges, at depths apart.
Scene scene_of_points(int count) {
  Scene scene = one_triangle({glm::vec3(-1, -1, -3), glm::vec3(1, -1, -3), glm::vec3(0, 1, -3)});
  Mesh& mesh = scene.meshes[0];
  mesh.positions.clear();
  mesh.triangles.clear();
  std::mt19937 random(31);
  std::uniform_real_distribution<float> x(-3.0f, 3.0f), y(-2.0f, 2.0f), z(-3.5f, -2.5f);
  for (int i = 0; i < count; ++i) {
    mesh.positions.push_back({x(random), y(random), z(random)});
    mesh.colours.push_back(glm::vec3(float(i % 7) / 6.0f, float(i % 5) / 4.0f, 1.0f));
    mesh.points.push_back(i);
  }
  return scene;
}

// How many pixels each primitive won.
std::map<std::uint32_t, std::size_t> pixels_of_each(const Frame& frame) {
  std::map<std::uint32_t, std::size_t> drawn;
  for (std::uint32_t id : frame.primitive) {
    if (id != Frame::no_primitive) ++drawn[id];
  }
  return drawn;
}

TEST(GlPipelines, PointsOfEverySizeAreGlsSquaresOnEverySide) {
  // 400 points over a 97x61 image and past its edges, as glPointSize squares: GL keeps a point
  // whose centre is inside the view, cut at the image's edges, and drops the others, however far
  // their squares would reach in; cpu-raster under lines=gl must draw the same pixels.
  const Scene scene = scene_of_points(400);
  RenderRequest request;
  request.width = 97;
  request.height = 61;
  request.shading = Shading::gouraud;
  request.rules = gl_rules();
  for (const int size : {1, 2, 3, 4, 7, 9}) {
    request.point_size = size;
    const Frame cpu = render_with("cpu-raster", scene, request);
    for (const char* pipeline : {"gl-shader", "gl-fixed"}) {
      const CompareResult r = compare(cpu, render_with(pipeline, scene, request), ComparePolicy{});
      EXPECT_EQ(r.causes->coverage, 0u) << pipeline << " size " << size;
      EXPECT_EQ(r.causes->visibility, 0u) << pipeline << " size " << size;
      EXPECT_LE(r.max_abs_overall, 1) << pipeline << " size " << size;
    }
    // The notes' squares are cut at the image's edges, not dropped: where GL drops a point whose
    // centre is just outside, they draw its part inside.
    RenderRequest notes = request;
    notes.rules.lines = Lines::dda;
    const std::size_t gl_drawn = pixels_of_each(cpu).size();
    const std::size_t notes_drawn = pixels_of_each(render_with("cpu-raster", scene, notes)).size();
    if (size >= 3) EXPECT_GT(notes_drawn, gl_drawn) << "size " << size;
  }
}

TEST(GlPipelines, APointInsideIsASquareOfItsSizeUnderBothRules) {
  // One point at the middle of a 64x64 image, by hand: size x size pixels whichever rule draws
  // it, and at the fitted size (64 / 128 rounds to 1; at least 2) a 2 x 2 square.
  Scene scene = scene_of_points(0);
  scene.meshes[0].positions = {{0.013f, -0.021f, -3.0f}};
  scene.meshes[0].points = {0};
  RenderRequest request;
  request.width = request.height = 64;
  request.rules = gl_rules();
  for (const Lines lines : {Lines::gl, Lines::dda}) {
    request.rules.lines = lines;
    for (const int size : {0, 1, 2, 5, 8, 40}) {
      request.point_size = size;
      const int side = size == 0 ? 2 : size;
      const std::map<std::uint32_t, std::size_t> drawn =
          pixels_of_each(render_with("cpu-raster", scene, request));
      ASSERT_EQ(drawn.size(), 1u) << "size " << size;
      EXPECT_EQ(drawn.begin()->second, std::size_t(side * side))
          << "size " << size << ", lines " << int(lines);
    }
  }
}

TEST(GlPipelines, NearestTexelsAtTheEdgesOfTexturesOfAnySizeAreGlsOnEverySide) {
  // A tilted quad in textures of sizes that are and are not powers of two (llvmpipe wraps the
  // former by a mask, the others by their fraction), repeated or clamped to the edge, its
  // texture coordinates spread from below 0 to past 2, or held on a texel edge along the whole
  // quad: v = 0 or 1, u = 1 or -1, as models' seams have them. Lit by ambient 1 alone with Kd 1,
  // each pixel is its texel; every pipeline must take the same texel at every pixel. On a held edge
  // the lookup turns on the last bit of the coordinate: GL's is (s, t) / q with q = 1 interpolated
  // (texture_sampling.h).
  Scene scene = one_triangle({glm::vec3(-3, -3, -2.5f), glm::vec3(3, -3, -4), glm::vec3(3, 3, -4)});
  Mesh& mesh = scene.meshes[0];
  mesh.positions.push_back({-3, 3, -2.5f});
  mesh.triangles = {{{Corner{0, 0}, Corner{1, 1}, Corner{2, 2}}, 0},
                    {{Corner{0, 0}, Corner{2, 2}, Corner{3, 3}}, 0}};
  scene.settings.ambient = 1.0f;
  scene.lights[0].strength = 0.0f;
  Material material;
  material.diffuse = glm::vec3(1.0f);
  material.specular = glm::vec3(0.0f);
  material.diffuse_texture = 0;
  scene.materials.push_back(material);
  const std::vector<std::vector<glm::vec2>> uv_sets = {
      {{-1.3f, -0.7f}, {2.2f, -0.7f}, {2.2f, 1.9f}, {-1.3f, 1.9f}},  // spread
      {{-1.3f, 0.0f}, {2.2f, 0.0f}, {2.2f, 0.0f}, {-1.3f, 0.0f}},    // v = 0 throughout
      {{0.2f, 1.0f}, {0.9f, 1.0f}, {0.9f, 1.0f}, {0.2f, 1.0f}},      // v = 1
      {{1.0f, -0.6f}, {1.0f, -0.6f}, {1.0f, 2.1f}, {1.0f, 2.1f}},    // u = 1
      {{-1.0f, 0.0f}, {-1.0f, 0.0f}, {-1.0f, 3.0f}, {-1.0f, 3.0f}},  // u = -1, v 0 to 3
  };
  RenderRequest request;
  request.width = 161;
  request.height = 123;
  request.rules = gl_rules();
  for (glm::ivec2 size : {glm::ivec2(7, 5), glm::ivec2(13, 11), glm::ivec2(16, 8)}) {
    Image texels(size.x, size.y);
    for (int y = 0; y < size.y; ++y)  // every texel its own colour
      for (int x = 0; x < size.x; ++x)
        texels.at(x, y) = {std::uint8_t(x * 17), std::uint8_t(y * 19), 90, 255};
    scene.textures = {Texture{"texels", texels}};
    for (std::size_t set = 0; set < uv_sets.size(); ++set) {
      mesh.uvs = uv_sets[set];
      for (bool clamp : {false, true}) {  // GL_REPEAT, or GL_CLAMP_TO_EDGE (MTL -clamp on)
        scene.materials[0].clamp_texture = clamp;
        for (Shading shading : {Shading::flat, Shading::gouraud}) {
          request.shading = shading;
          const Frame cpu = render_with("cpu-raster", scene, request);
          EXPECT_GT(covered(cpu), cpu.primitive.size() * 9 / 10);
          for (const char* pipeline : {"gl-shader", "gl-fixed"}) {
            EXPECT_EQ(pixels_differing(cpu, render_with(pipeline, scene, request)), 0u)
                << pipeline << ", " << size.x << "x" << size.y << ", coordinates " << set
                << (clamp ? ", clamped" : ", repeated") << ", shading " << int(shading);
          }
        }
      }
    }
  }
}

TEST(GlPipelines, PointsAndLinesAloneLandOnTheSamePixelsOnEverySide) {
  // 3000 points scattered in front of the camera, many within 1/512 pixel of a pixel's edge,
  // where llvmpipe's 1/256 snap decides (llvmpipe/points.h), and 60 lines reaching from 3 to
  // 14 units away: with no triangle, their own ends must set the depth range, or GL's clipper
  // cuts the lines at a far plane cpu-raster does not have (depth_range.cpp).
  Scene scene = one_triangle({glm::vec3(-1, -1, -3), glm::vec3(1, -1, -3), glm::vec3(0, 1, -3)});
  Mesh& mesh = scene.meshes[0];
  mesh.triangles.clear();
  std::mt19937 random(12);
  std::uniform_real_distribution<float> across(-1.0f, 1.0f), away(3.0f, 14.0f);
  for (int i = 0; i < 3000; ++i) {
    const float d = away(random);
    mesh.positions.push_back({across(random) * d * 0.5f, across(random) * d * 0.5f, -d});
    mesh.points.push_back(int(mesh.positions.size()) - 1);
  }
  for (int i = 0; i < 60; ++i) {
    mesh.positions.push_back({across(random), across(random), -3.0f});
    mesh.positions.push_back({across(random) * 7.0f, across(random) * 7.0f, -14.0f});
    const int end = int(mesh.positions.size()) - 1;
    mesh.lines.push_back({end - 1, end});
  }
  mesh.colours.assign(mesh.positions.size(), glm::vec3(1.0f));
  RenderRequest request;
  request.width = 203;
  request.height = 157;
  request.shading = Shading::gouraud;
  request.rules = gl_rules();
  auto same_primitives_everywhere = [&](const char* what) {
    SCOPED_TRACE(what);
    const Frame cpu = render_with("cpu-raster", scene, request);
    EXPECT_GT(covered(cpu), 1000u);
    expect_the_same_primitives(cpu, scene, request);
  };
  same_primitives_everywhere("points and lines");
  mesh.points.clear();
  same_primitives_everywhere("lines alone");
}

TEST(GlPipelines, GlFixedSaysWhenItDrawsAShininessPastGlsLimit) {
  // GL_SHININESS goes to 128 (GL 2.1, glMaterial); an MTL may say Ns 200 (assimp's
  // cube_usemtl). gl-fixed says so when the scene is loaded, and draws what it says: 128.
  // A small triangle, seen close, all within a few degrees of its highlight's peak.
  Scene scene = one_triangle(
      {glm::vec3(-0.1f, -0.1f, -3), glm::vec3(0.1f, -0.1f, -3), glm::vec3(0, 0.1f, -3)});
  scene.camera.plane_height = 0.12f;
  Material material;
  material.name = "shiny";
  material.specular = glm::vec3(0.6f);
  material.shininess = 200.0f;
  paint_first_triangle(scene, material);
  RenderRequest request;
  request.width = request.height = 64;
  request.shading = Shading::gouraud;
  request.rules = gl_rules();
  EXPECT_FALSE(find_pipeline("gl-fixed").draws_shininess(200.0f));
  EXPECT_TRUE(find_pipeline("gl-fixed").draws_shininess(128.0f));
  EXPECT_TRUE(find_pipeline("gl-shader").draws_shininess(200.0f));
  Frame fixed;
  {
    WarningCapture warnings;
    fixed = render_with("gl-fixed", scene, request);
    ASSERT_EQ(warnings.messages.size(), 1u);
    EXPECT_NE(warnings.messages[0].find("'shiny' has Ns 200"), std::string::npos);
    EXPECT_NE(warnings.messages[0].find("128"), std::string::npos);
  }
  const Frame shader_200 = render_with("gl-shader", scene, request);
  scene.materials[0].shininess = 128.0f;
  const Frame cpu_128 = render_with("cpu-raster", scene, request);
  EXPECT_LE(compare(cpu_128, fixed, ComparePolicy{}).max_abs_overall, 1);
  EXPECT_GT(pixels_differing(shader_200, fixed), 50u);  // and 200 is not 128
}

TEST(GlPipelines, ThousandsOfSmallTrianglesCoverTheSamePixelsAtAnOddSize) {
  // 20,000 triangles a few pixels across at 509x431, where W/2 and H/2 are not powers of two:
  // many corners land within an ulp of half a 1/256 step, where the snap decides a pixel on
  // an edge. Every pixel is the same triangle's on every side.
  std::mt19937 random(2);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  Scene scene = scene_of_triangles(20000, [&] {
    const glm::vec3 centre{u(random) * 2.0f, u(random) * 2.0f, -5.0f + u(random) * 2.0f};
    std::array<glm::vec3, 3> corners;
    for (glm::vec3& corner : corners)
      corner = centre + glm::vec3(u(random), u(random), u(random)) * 0.04f;
    return corners;
  });
  scene.camera.position = {0.3f, 0.2f, 0.1f};
  look_at(scene.camera, {0.05f, -0.02f, -5.0f});
  scene.camera.focal_length = 0.7f;
  scene.camera.plane_height = 0.9f;
  RenderRequest request;
  request.width = 509;
  request.height = 431;
  request.shading = Shading::gouraud;
  request.rules = gl_rules();
  const Frame cpu = render_with("cpu-raster", scene, request);
  EXPECT_GT(covered(cpu), 20000u);
  expect_the_same_primitives(cpu, scene, request);
}

TEST(GlPipelines, SliversAreCulledByTheirSnappedAreaOnEverySide) {
  // 20,000 slivers, each a long triangle whose middle corner lies a ten-thousandth to a tenth of
  // a pixel off the line through the other two, with back faces culled: llvmpipe decides a face by
  // the sign of its area after the corners snap to 1/256 pixel, where a sliver can turn over, not
  // by its area in float (coverage.h, llvmpipe_front_facing).
  std::mt19937 random(4);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  const Scene scene = scene_of_triangles(20000, [&] {
    const glm::vec3 a{u(random) * 1.2f, u(random) * 1.2f, -3.0f + u(random) * 0.5f};
    const glm::vec3 b = a + glm::vec3(u(random), u(random), u(random)) * 0.1f;
    const glm::vec3 off =
        glm::vec3(u(random), u(random), 0.0f) * 2e-5f * std::pow(10.0f, 2.0f * u(random));
    return std::array<glm::vec3, 3>{a, 0.5f * (a + b) + off, b};
  });
  RenderRequest request;
  request.width = 509;
  request.height = 431;
  request.shading = Shading::flat;
  request.rules = gl_rules();
  request.rules.faces = Faces::cull_back;
  const Frame cpu = render_with("cpu-raster", scene, request);
  EXPECT_GT(covered(cpu), 300u);  // about half the slivers are front faces; few cover a centre
  expect_the_same_primitives(cpu, scene, request);
}
