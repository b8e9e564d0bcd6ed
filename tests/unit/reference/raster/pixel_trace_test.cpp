// cpu-raster's pixel trace (Renderer::trace_pixel) against the frame it explains: on the built-in
// scenes, under both presets and mixtures of their rules, every shading mode and wireframe, a
// pixel's trace must hold what the frame holds there, bit for bit, and its parts must add up
// (barycentrics to the sample, the lights to the light, the light to the colour), each worked
// out here by hand from the trace's fields and the scene.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "pipeline/pixel_trace.h"
#include "raster/cpu_raster.h"
#include "raytrace/cpu_ray.h"
#include "render_once.h"
#include "scene/camera.h"
#include "scene/scene_file.h"

using namespace pipediff;

namespace {

constexpr int side = 96;

struct Case {
  std::string scene;
  std::string rules;  // a --rules specification
  Shading shading;
  bool wireframe;
};

std::string name_of(Shading shading) {
  switch (shading) {
    case Shading::flat: return "flat";
    case Shading::gouraud: return "gouraud";
    case Shading::phong: return "phong";
  }
  return "?";
}

std::string case_name(const Case& c) {
  return c.scene + " " + c.rules + " " + name_of(c.shading) + (c.wireframe ? " wireframe" : "");
}

// Both presets, and each mixed with the other's value of the rules a trace reports on, so that
// every depth store, colour conversion, fill and stroke is traced.
const std::vector<std::string>& rule_specs() {
  static const std::vector<std::string> specs = {
      "notes",
      "gl",
      "notes,depth=window-z24,colour=round-even,coverage=pixel-centre,interpolation=perspective,"
      "lines=gl,specular=half-vector,falloff=gl,ambient=add,flat=provoking-vertex,texture=gl-"
      "bilinear",
      "gl,coverage=rakes,depth=inverse-z,colour=clamp-truncate,lines=dda,texture=nearest",
  };
  return specs;
}

RenderRequest request_for(const Case& c) {
  RenderRequest request;
  request.width = side;
  request.height = side;
  request.shading = c.shading;
  request.wireframe = c.wireframe;
  request.rules = parse_rules(c.rules).rules;
  return request;
}

std::uint32_t bits(float f) { return std::bit_cast<std::uint32_t>(f); }

// Twice the signed area of (a, b, c), in double.
double twice_area(glm::vec2 a, glm::vec2 b, glm::vec2 c) {
  return (double(b.x) - a.x) * (double(c.y) - a.y) - (double(b.y) - a.y) * (double(c.x) - a.x);
}

// The light a trace's lights add up to, with ambient as its rule says (notes 5.4). Under
// transform=matrix the point is lit in GL's eye coordinates, where the model-view matrix has
// taken the lights.
void expect_lights_add_up(const PixelTrace& t, const Scene& scene, const RenderRequest& request) {
  ASSERT_EQ(t.lights.size(), scene.lights.size());
  glm::vec3 diffuse(0.0f), specular(0.0f);
  const glm::vec3 n = glm::normalize(t.attributes.normal);
  for (std::size_t i = 0; i < t.lights.size(); ++i) {
    const TracedLight& l = t.lights[i];
    const Light& light = scene.lights[i];
    EXPECT_EQ(l.light, int(i));
    // The terms from the scene, by hand (notes 5.1, 5.2), to float precision.
    const glm::vec3 light_position =
        request.rules.transform == Transform::matrix
            ? glm::vec3(world_to_camera_matrix(scene.camera) * glm::vec4(light.position, 1.0f))
            : light.position;
    const glm::vec3 to_light = light_position - t.attributes.world;
    const float d = glm::length(to_light);
    EXPECT_NEAR(l.distance, d, 1e-5f * d);
    const float proximity =
        request.rules.falloff == Falloff::inverse_square
            ? light.strength / (4.0f * 3.14159265f * d * d)
            : 1.0f / (light.attenuation.x + light.attenuation.y * d + light.attenuation.z * d * d);
    EXPECT_NEAR(l.falloff, proximity, 1e-5f * proximity);
    EXPECT_NEAR(l.incidence, std::max(0.0f, glm::dot(n, to_light / d)), 1e-5f);
    EXPECT_GE(l.specular_factor, 0.0f);
    EXPECT_LE(l.specular_factor, 1.0f + 1e-6f);
    // Each light's share is its colour times P times D (or the highlight), exactly.
    EXPECT_EQ(l.diffuse, light.colour * (l.falloff * l.incidence));
    EXPECT_EQ(l.specular, light.colour * (l.falloff * l.specular_factor));
    diffuse += l.diffuse;
    specular += l.specular;
  }
  const glm::vec3 ambient(t.ambient);
  EXPECT_EQ(t.ambient, scene.settings.ambient);
  EXPECT_EQ(t.ambient_rule, request.rules.ambient);
  diffuse = t.ambient_rule == Ambient::floor ? glm::max(diffuse, ambient) : diffuse + ambient;
  EXPECT_EQ(t.diffuse_light, diffuse);
  EXPECT_EQ(t.specular_light, specular);
}

// The colour from the trace's light and colours, as surface_shading's shade_point makes it.
glm::vec3 colour_by_hand(const PixelTrace& t) {
  if (t.clamped_at_vertices) return t.texel * t.diffuse_light + t.specular_light;
  return (t.attributes.base * t.texel) * t.diffuse_light + t.specular_colour * t.specular_light;
}

// The history as the depth test would decide it: a fragment passes when it is nearer than the
// frame's far depth (0) and every fragment that passed before it.
void expect_history_consistent(const PixelTrace& t) {
  float nearest = 0.0f;
  const TracedFragment* last_passed = nullptr;
  for (const TracedFragment& f : t.history) {
    EXPECT_EQ(f.passed_depth_test, f.depth > nearest);
    if (f.passed_depth_test) {
      nearest = f.depth;
      last_passed = &f;
    }
  }
  if (t.primitive == Frame::no_primitive) {
    EXPECT_EQ(last_passed, nullptr);
  } else {
    ASSERT_NE(last_passed, nullptr);
    EXPECT_EQ(last_passed->primitive, t.primitive);
    EXPECT_EQ(bits(last_passed->depth), bits(t.depth));
  }
}

void expect_rules_listed(const PixelTrace& t, const RenderRequest& request) {
  const std::string all = "," + describe_rules(request.rules) + ",";
  for (const std::string& setting : t.rules) {
    EXPECT_NE(all.find("," + setting + ","), std::string::npos) << setting;
  }
  auto listed = [&](RuleId id) {
    const std::string setting = describe(id).setting(rule_value(request.rules, id));
    return std::find(t.rules.begin(), t.rules.end(), setting) != t.rules.end();
  };
  const bool triangle = t.kind == PixelTrace::Kind::triangle || t.kind == PixelTrace::Kind::edge;
  EXPECT_EQ(listed(RuleId::depth), t.kind != PixelTrace::Kind::none);
  EXPECT_EQ(listed(RuleId::colour_out), t.kind != PixelTrace::Kind::none);
  EXPECT_EQ(listed(RuleId::coverage), t.kind == PixelTrace::Kind::triangle);
  EXPECT_EQ(listed(RuleId::lines), t.kind == PixelTrace::Kind::edge);
  EXPECT_EQ(listed(RuleId::specular), triangle);
  EXPECT_EQ(listed(RuleId::flat), triangle && request.shading == Shading::flat);
  EXPECT_EQ(listed(RuleId::texture), t.textured);
  EXPECT_FALSE(listed(RuleId::intersect));
}

// Everything a trace must agree with, at pixel (x, y) of `frame`.
void expect_trace_explains(const PixelTrace& t, const Frame& frame, const Scene& scene,
                           const RenderRequest& request, int x, int y) {
  const std::size_t i = frame.index(x, y);
  ASSERT_EQ(t.x, x);
  ASSERT_EQ(t.y, y);
  // What the frame holds, bit for bit.
  EXPECT_EQ(t.primitive, frame.primitive[i]);
  EXPECT_EQ(bits(t.depth), bits(frame.depth[i]));
  EXPECT_EQ(t.rgba, frame.colour[i]);
  EXPECT_EQ(t.history.empty(), frame.primitive[i] == Frame::no_primitive);
  expect_history_consistent(t);
  expect_rules_listed(t, request);
  if (t.primitive == Frame::no_primitive) {
    EXPECT_EQ(t.kind, PixelTrace::Kind::none);
    return;
  }
  EXPECT_EQ(t.kind, request.wireframe ? PixelTrace::Kind::edge : PixelTrace::Kind::triangle);
  // A triangle, or under near=clip a wireframe triangle's edge that the clip left (a line).
  const bool clipped_edge = request.wireframe && request.rules.near_plane == NearPlane::clip;
  EXPECT_TRUE(t.corner_count == 3 || (clipped_edge && t.corner_count == 2)) << t.corner_count;

  // The barycentrics: weights summing to 1 that take the corners to the sample.
  const auto& c = t.corners;
  if (t.corner_count == 3 && std::abs(twice_area(c[0], c[1], c[2])) > 1e-2) {
    const glm::vec3 b = t.barycentric;
    EXPECT_NEAR(b.x + b.y + b.z, 1.0f, 1e-4f);
    const glm::vec2 at = b.x * c[0] + b.y * c[1] + b.z * c[2];
    const float scale = std::max({1.0f, glm::length(c[0]), glm::length(c[1]), glm::length(c[2])});
    EXPECT_NEAR(at.x, t.sample.x, 1e-4f * scale);
    EXPECT_NEAR(at.y, t.sample.y, 1e-4f * scale);
  }
  // GL's rules sample at the pixel centre; the notes' at the rake's or line's step, near it.
  const bool at_centre = request.wireframe ? request.rules.lines == Lines::gl
                                           : request.rules.coverage == Coverage::pixel_centre;
  if (at_centre) {
    EXPECT_EQ(t.sample, glm::vec2(float(x), float(y)));
  } else {
    EXPECT_LE(std::abs(t.sample.x - float(x)), 2.0f);
    EXPECT_LE(std::abs(t.sample.y - float(y)), 2.0f);
  }

  // The light and the colour.
  EXPECT_EQ(t.lit_per_pixel, request.shading == Shading::phong);
  if (t.lit_per_pixel) {
    expect_lights_add_up(t, scene, request);
  } else {
    EXPECT_TRUE(t.lights.empty());
    EXPECT_EQ(t.diffuse_light, t.attributes.diffuse_light);
    EXPECT_EQ(t.specular_light, t.attributes.specular_light);
  }
  EXPECT_EQ(t.colour, colour_by_hand(t));
  const bool round_even = request.rules.colour_out == ColourOut::clamp_round_even;
  EXPECT_EQ(t.rgba, round_even ? to_rgba8_round_even(t.colour) : to_rgba8_truncate(t.colour));
  if (!t.textured) {
    EXPECT_EQ(t.texel, glm::vec3(1.0f));
  }
}

// `count` seeded random pixels and every pixel of the middle row.
std::vector<glm::ivec2> pixels_to_trace(unsigned seed, int count) {
  std::mt19937 random(seed);
  std::uniform_int_distribution<int> coordinate(0, side - 1);
  std::vector<glm::ivec2> pixels;
  for (int k = 0; k < count; ++k) pixels.push_back({coordinate(random), coordinate(random)});
  for (int x = 0; x < side; ++x) pixels.push_back({x, side / 2});
  return pixels;
}

}  // namespace

TEST(PixelTrace, ExplainsEveryTracedPixelOfTheFrame) {
  unsigned seed = 20240601;
  for (const std::string scene_name : {"cornell", "sphere", "cornell-textured"}) {
    const Scene scene = load_scene(scene_name);
    auto renderer = make_cpu_raster_renderer(2);
    renderer->load(scene);
    // The sphere's 2,976 triangles make each trace cost milliseconds (the vertex stage runs for
    // every one): there, the presets only and fewer random pixels.
    const bool large = scene_name == "sphere";
    const std::vector<std::string> specs =
        large ? std::vector<std::string>{"notes", "gl"} : rule_specs();
    for (const std::string& rules : specs) {
      for (Shading shading : {Shading::flat, Shading::gouraud, Shading::phong}) {
        for (bool wireframe : {false, true}) {
          const Case c{scene_name, rules, shading, wireframe};
          SCOPED_TRACE(case_name(c));
          const RenderRequest request = request_for(c);
          const Frame frame = renderer->render(request);
          int drawn = 0, textured = 0;
          for (glm::ivec2 p : pixels_to_trace(seed++, large ? 60 : 200)) {
            SCOPED_TRACE("pixel " + std::to_string(p.x) + ", " + std::to_string(p.y));
            const std::optional<PixelTrace> trace = renderer->trace_pixel(request, p.x, p.y);
            ASSERT_TRUE(trace.has_value());
            expect_trace_explains(*trace, frame, scene, request, p.x, p.y);
            drawn += trace->primitive != Frame::no_primitive;
            textured += trace->textured;
            if (::testing::Test::HasFailure()) return;  // one pixel's story is enough
          }
          EXPECT_GT(drawn, 20);  // the traces met the scene, not only the background
          if (scene_name == "cornell-textured" && !wireframe) {
            EXPECT_GT(textured, 0);
          }
        }
      }
    }
  }
}

TEST(PixelTrace, BackgroundPixelHasNoHistory) {
  const Scene scene = load_scene("cornell");
  auto renderer = make_cpu_raster_renderer(2);
  renderer->load(scene);
  RenderRequest request = request_for({"cornell", "notes", Shading::phong, true});
  const Frame frame = renderer->render(request);
  std::size_t i = 0;
  while (i < frame.primitive.size() && frame.primitive[i] != Frame::no_primitive) ++i;
  ASSERT_LT(i, frame.primitive.size()) << "a wireframe leaves background somewhere";
  const int x = int(i % side), y = int(i / side);
  const PixelTrace trace = *renderer->trace_pixel(request, x, y);
  EXPECT_EQ(trace.kind, PixelTrace::Kind::none);
  EXPECT_TRUE(trace.history.empty());
  EXPECT_TRUE(trace.rules.empty());
  EXPECT_EQ(trace.rgba, frame.colour[i]);
  EXPECT_EQ(trace.rgba, to_rgba8_truncate(scene.settings.background));
}

TEST(PixelTrace, OverlappingSurfacesLeaveAHistory) {
  // The Cornell box's back wall lies behind its blocks: somewhere a fragment loses the test.
  const Scene scene = load_scene("cornell");
  auto renderer = make_cpu_raster_renderer(2);
  renderer->load(scene);
  const RenderRequest request = request_for({"cornell", "notes", Shading::flat, false});
  int with_losers = 0;
  for (int x = 0; x < side; ++x) {
    const PixelTrace trace = *renderer->trace_pixel(request, x, side / 2);
    for (const TracedFragment& f : trace.history) with_losers += !f.passed_depth_test;
  }
  EXPECT_GT(with_losers, 0);
}

TEST(PixelTrace, TracingLeavesLaterRendersAsTheyWere) {
  const Scene scene = load_scene("sphere");
  auto renderer = make_cpu_raster_renderer(2);
  renderer->load(scene);
  for (const std::string rules : {"notes", "gl"}) {
    const RenderRequest request = request_for({"sphere", rules, Shading::phong, false});
    const Frame before = renderer->render(request);
    const int frames = renderer->setup_counts().frames;
    for (int x = 0; x < side; x += 7) ASSERT_TRUE(renderer->trace_pixel(request, x, x).has_value());
    EXPECT_EQ(renderer->setup_counts().frames, frames) << "a trace draws no frame";
    const Frame after = renderer->render(request);
    EXPECT_EQ(after.colour, before.colour);
    EXPECT_EQ(after.primitive, before.primitive);
    ASSERT_EQ(after.depth.size(), before.depth.size());
    for (std::size_t i = 0; i < before.depth.size(); ++i)
      ASSERT_EQ(bits(after.depth[i]), bits(before.depth[i]));
  }
}

TEST(PixelTrace, PixelOutsideTheImageThrowsOutOfRange) {
  const Scene scene = load_scene("cornell");
  auto renderer = make_cpu_raster_renderer(2);
  renderer->load(scene);
  const RenderRequest request = request_for({"cornell", "notes", Shading::flat, false});
  for (glm::ivec2 p :
       {glm::ivec2{-1, 0}, glm::ivec2{0, -1}, glm::ivec2{side, 0}, glm::ivec2{0, side}}) {
    EXPECT_THROW(renderer->trace_pixel(request, p.x, p.y), std::out_of_range);
  }
  EXPECT_TRUE(renderer->trace_pixel(request, side - 1, side - 1).has_value());
}

TEST(PixelTrace, TraceBeforeLoadIsALogicError) {
  auto renderer = make_cpu_raster_renderer(2);
  EXPECT_THROW(renderer->trace_pixel(request_for({"cornell", "notes", Shading::flat, false}), 0, 0),
               std::logic_error);
}

TEST(PixelTrace, PipelinesThatCannotTraceSayNothing) {
  const Scene scene = load_scene("cornell");
  auto renderer = make_cpu_ray_renderer(2);
  renderer->load(scene);
  const RenderRequest request = test::fitted(
      request_for({"cornell", "notes", Shading::phong, false}), renderer->capabilities());
  EXPECT_NO_THROW(renderer->render(request));
  EXPECT_FALSE(renderer->trace_pixel(request, 10, 10));
}
