// cpu-ray: camera rays, the nearest hit, shading and shadows.
#include "raytrace/cpu_ray.h"

#include <algorithm>
#include <atomic>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <glm/geometric.hpp>

#include "base/error.h"
#include "pipeline/depth_range.h"
#include "pipeline/near_cull.h"
#include "raster/projection.h"
#include "raytrace/bvh.h"
#include "raytrace/ray_packet.h"
#include "scene/camera.h"
#include "scene/scene_info.h"
#include "shading/surface_shading.h"

namespace pipediff {
namespace {

// notes 3.4 run backwards. The projection puts camera-space (x, y, z) at u = f x / (f + |z|) on
// an image plane through the camera position, seen from a centre of projection f behind it.
// Pixel (x, y), an integer at a pixel's centre with y down, is the plane point
// u = (x - cx) / ppu, v = (cy - y) / ppu; the ray leaves it pointing away from the centre of
// projection, so every hit (t > 0) lies in front of the camera (z < 0), where cpu-raster draws.
Ray camera_ray(const Camera& camera, const ImagePlane& plane, int x, int y) {
  const float u = (float(x) - plane.centre.x) / plane.pixels_per_unit;
  const float v = (plane.centre.y - float(y)) / plane.pixels_per_unit;
  return {camera.position + camera.orientation * glm::vec3(u, v, 0.0f),
          camera.orientation * glm::vec3(u, v, -plane.focal_length)};
}

// A 64-bit mix (splitmix64's finaliser): seeds that differ in one bit give unrelated streams.
std::uint64_t mix(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

// Shadow rays. Hard: is the point light in sight? Soft: the light grown to a sphere, the
// fraction of `samples` points on it (on the disc it shows the point) in sight. Each point seeds
// its own samples from its position, so the picture is the same on any number of threads and on
// every run.
class RayShadows final : public LightVisibility {
 public:
  RayShadows(const Bvh& bvh, const std::vector<Light>& lights, int samples, float radius,
             float offset)
      : bvh_(bvh), lights_(lights), samples_(samples), radius_(radius), offset_(offset) {}

  float operator()(glm::vec3 point, glm::vec3 normal, std::size_t light) const override {
    const glm::vec3 centre = lights_[light].position;
    // Start just off the surface on the light's side, so the ray cannot hit its own triangle.
    const float side = glm::dot(normal, centre - point) >= 0.0f ? 1.0f : -1.0f;
    const glm::vec3 origin = point + normal * (side * offset_);
    if (samples_ <= 0) return in_sight(origin, centre) ? 1.0f : 0.0f;
    std::uint64_t state = mix(std::uint64_t(std::bit_cast<std::uint32_t>(point.x)) ^
                              std::uint64_t(std::bit_cast<std::uint32_t>(point.y)) << 21 ^
                              std::uint64_t(std::bit_cast<std::uint32_t>(point.z)) << 42 ^ light);
    auto uniform = [&state] {  // in [0, 1)
      state = mix(state + 0x9e3779b97f4a7c15ull);
      return float(state >> 40) * 0x1.0p-24f;
    };
    // A sphere seen from the point is a disc facing it: sample that disc uniformly by area.
    const glm::vec3 axis = glm::normalize(origin - centre);
    const glm::vec3 helper = std::abs(axis.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    const glm::vec3 across = glm::normalize(glm::cross(axis, helper));
    const glm::vec3 up = glm::cross(axis, across);
    int seen = 0;
    for (int i = 0; i < samples_; ++i) {
      const float r = radius_ * std::sqrt(uniform()), angle = 6.2831853f * uniform();
      seen += in_sight(origin, centre + r * (std::cos(angle) * across + std::sin(angle) * up));
    }
    return float(seen) / float(samples_);
  }

 private:
  bool in_sight(glm::vec3 origin, glm::vec3 target) const {
    // t runs from 0 at the origin to 1 at the light; anything strictly between blocks it.
    return !bvh_.any_hit({origin, target - origin}, 1.0f - 1e-4f, 1e-4f);
  }

  const Bvh& bvh_;
  const std::vector<Light>& lights_;
  int samples_;
  float radius_, offset_;
};

// What the rays can hit, with where each triangle's attributes live.
struct TraceScene {
  std::vector<WorldMesh> worlds;  // per instance
  struct Source {
    int instance;
    const Triangle* triangle;
    std::uint32_t id;  // scene-wide: triangles of every instance in order, as cpu-raster counts
  };
  std::vector<Source> sources;  // by BVH input index
  Bvh bvh;
  double build_ms = 0.0;  // scene to BVH
  bool reused = false;    // by a render after the one that built it
};

// Every triangle the near rule keeps (`culled`: near_cull.h, by scene-wide index).
TraceScene build_trace_scene(const Scene& scene, const std::vector<bool>& culled) {
  TraceScene trace;
  std::vector<TriangleVertices> triangles;
  std::uint32_t id = 0;
  for (std::size_t i = 0; i < scene.instances.size(); ++i) {
    const Mesh& mesh = scene.meshes[scene.instances[i].mesh];
    trace.worlds.push_back(to_world(mesh, scene.instances[i].model_to_world, true));
    const WorldMesh& world = trace.worlds.back();
    for (const Triangle& triangle : mesh.triangles) {
      // notes 3.5 (near=cull): a triangle with a vertex behind the camera is not drawn at all.
      // Under near=clip every triangle is kept and the rays start at GL's near plane instead.
      if (!culled[id]) {
        TriangleVertices corners;
        for (int k = 0; k < 3; ++k) corners[k] = world.positions[triangle.corners[k].position];
        triangles.push_back(corners);
        trace.sources.push_back({int(i), &triangle, id});
      }
      ++id;
    }
  }
  trace.bvh = build_bvh(triangles);
  return trace;
}

// Screen-space weights of pixel (x, y) for corners k = 1, 2: the notes' affine interpolation,
// what the rakes would give at that pixel.
bool screen_weights(const Scene& scene, const ImagePlane& plane, const TriangleVertices& p, int x,
                    int y, float& b1, float& b2) {
  glm::vec2 q[3];
  for (int k = 0; k < 3; ++k) q[k] = project_to_pixel(world_to_camera(scene.camera, p[k]), plane);
  const glm::vec2 e1 = q[1] - q[0], e2 = q[2] - q[0], d = glm::vec2(x, y) - q[0];
  const float area = e1.x * e2.y - e1.y * e2.x;
  if (area == 0.0f) return false;
  b1 = (d.x * e2.y - d.y * e2.x) / area;
  b2 = (e1.x * d.y - e1.y * d.x) / area;
  return true;
}

// One picture of the scene through the rays and the BVH of `trace`.
Frame trace_image(const Scene& scene, const TraceScene& trace, const RenderRequest& request,
                  std::string& report) {
  using clock = std::chrono::steady_clock;
  const auto built = clock::now();

  const PipelineRules& rules = request.rules;
  const ImagePlane plane = image_plane(scene.camera, request.width, request.height);
  const SceneStats stats = scene_stats(scene);
  const float scene_size =
      stats.bounds.empty ? 1.0f : std::max(glm::length(stats.bounds.max - stats.bounds.min), 1e-6f);
  const float light_radius =
      request.shadows.light_radius > 0.0f ? request.shadows.light_radius : 0.02f * scene_size;
  const RayShadows shadows(trace.bvh, scene.lights, request.shadows.samples, light_radius,
                           1e-4f * scene_size);
  LightingModel lighting;
  lighting.lights = &scene.lights;
  lighting.eye = scene.camera.position;
  lighting.ambient = scene.settings.ambient;
  lighting.specular = rules.specular;
  lighting.falloff = rules.falloff;
  lighting.ambient_rule = rules.ambient;
  if (request.shadows.enabled) lighting.visibility = &shadows;
  const IntersectMethod method = rules.intersect == Intersect::notes
                                     ? IntersectMethod::notes
                                     : IntersectMethod::moller_trumbore;

  Frame frame(request.width, request.height, to_rgba8_truncate(scene.settings.background), 0.0f);

  // A camera ray is at z = -t f, so GL's near plane (depth_range.h) is t = near / f.
  const float t_start = rules.near_plane == NearPlane::clip
                            ? scene_depth_range(scene).near_distance / scene.camera.focal_length
                            : default_t_min;
  // One pixel, given its camera ray's nearest hit: the nearest front-facing hit (back faces are
  // passed through when culled), its corners lit as cpu-raster lights them, the point between
  // them shaded.
  auto trace_pixel = [&](int x, int y, const Ray& ray, const std::optional<Hit>& first_hit) {
    float t_min = t_start;
    std::optional<Hit> hit;
    const TraceScene::Source* source = nullptr;
    for (int layer = 0; layer < 64; ++layer) {
      hit = layer == 0 ? first_hit : trace.bvh.closest_hit(ray, INFINITY, method, t_min);
      if (!hit) return;
      source = &trace.sources[hit->triangle];
      if (rules.faces != Faces::cull_back) break;
      const WorldMesh& world = trace.worlds[source->instance];
      const auto& c = source->triangle->corners;
      const glm::vec3 n =
          glm::cross(world.positions[c[1].position] - world.positions[c[0].position],
                     world.positions[c[2].position] - world.positions[c[0].position]);
      if (glm::dot(n, ray.direction) < 0.0f) break;  // counter-clockwise as seen: the front
      t_min = hit->t;
      hit.reset();
    }
    if (!hit) return;
    const Mesh& mesh = scene.meshes[scene.instances[source->instance].mesh];
    const WorldMesh& world = trace.worlds[source->instance];
    const ShadedTriangle shaded =
        shade_triangle(scene, lighting, rules, request.shading, mesh, world, *source->triangle);
    // notes 4: the hit is p1 + u e1 + v e2, so (u, v) are the weights of corners 2 and 3; in
    // world space they are the perspective-correct weights. Affine takes the screen's instead.
    float b1 = hit->u, b2 = hit->v;
    if (rules.interpolation == Interpolation::affine) {
      float s1, s2;
      if (screen_weights(scene, plane, shaded.positions, x, y, s1, s2)) b1 = s1, b2 = s2;
    }
    const Varyings first = b2 < 1.0f ? lerp(shaded.corners[0], shaded.corners[1], b1 / (1.0f - b2))
                                     : shaded.corners[0];
    const Varyings v = lerp(first, shaded.corners[2], b2);
    const glm::vec3 point = ray.origin + hit->t * ray.direction;
    const glm::vec3 colour = shade_point(scene, lighting, rules, shaded.surface, v);
    const std::size_t i = frame.index(x, y);
    frame.colour[i] = rules.colour_out == ColourOut::clamp_round_even ? to_rgba8_round_even(colour)
                                                                      : to_rgba8_truncate(colour);
    frame.depth[i] = 1.0f / std::abs(world_to_camera(scene.camera, point).z);
    frame.primitive[i] = source->id;
  };

  // Pixels [x0, x1) x [y0, y1), at most 4 x 4: their camera rays' first hits go through the BVH
  // together as one packet (ray_packet.h: the hits closest_hit gives, found for less), for the
  // notes' method one ray at a time.
  auto trace_block = [&](int x0, int y0, int x1, int y1) {
    RayPacket packet;
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x)
        packet.set(packet.count++, camera_ray(scene.camera, plane, x, y));
    PacketHits hits;
    if (method == IntersectMethod::moller_trumbore) {
      hits = closest_hits(trace.bvh, packet, INFINITY, t_start);
    } else {
      for (int k = 0; k < packet.count; ++k)
        hits[k] = trace.bvh.closest_hit(packet.ray(k), INFINITY, method, t_start);
    }
    int k = 0;
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x, ++k) trace_pixel(x, y, packet.ray(k), hits[k]);
  };

  // Tiles of 16 x 16 pixels handed to the threads in turn: neighbouring rays share BVH nodes.
  constexpr int tile = 16;
  const int tiles_x = (request.width + tile - 1) / tile,
            tiles_y = (request.height + tile - 1) / tile;
  std::atomic<int> next_tile{0};
  auto work = [&] {
    for (int t; (t = next_tile++) < tiles_x * tiles_y;) {
      const int x0 = (t % tiles_x) * tile, y0 = (t / tiles_x) * tile;
      for (int by = y0; by < std::min(y0 + tile, request.height); by += 4)
        for (int bx = x0; bx < std::min(x0 + tile, request.width); bx += 4)
          trace_block(bx, by, std::min(bx + 4, request.width), std::min(by + 4, request.height));
    }
  };
  const int threads = std::clamp(int(std::thread::hardware_concurrency()), 1, 64);
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();

  const double trace_ms = std::chrono::duration<double, std::milli>(clock::now() - built).count();
  const BvhStats& s = trace.bvh.stats;
  char line[512];
  std::snprintf(line, sizeof line,
                "cpu-ray: %zu triangles; BVH %d nodes (%d leaves, depth %d), %.1f MiB, built in "
                "%.1f ms (scene to BVH %.1f ms)%s; traced %dx%d on %d threads in %.1f ms "
                "(%.2f M camera rays/s)%s",
                trace.sources.size(), s.nodes, s.leaves, s.max_depth,
                double(s.bytes) / (1024.0 * 1024.0), s.build_ms, trace.build_ms,
                trace.reused ? ", kept from an earlier render" : "", request.width, request.height,
                threads, trace_ms, double(request.width) * request.height / (trace_ms * 1e3),
                lighting.visibility ? " with shadow rays" : "");
  report = line;
  return frame;
}

// The BVH is built for the triangles the near rule keeps and kept while that set stays the same
// (always, under near=clip; while no triangle crosses behind the camera, under near=cull).
class CpuRayRenderer final : public Renderer {
 public:
  CpuRayRenderer() : Renderer(cpu_ray_capabilities()) {}

 private:
  void on_load(const Scene&) override { trace_.reset(); }

  Frame draw(const Scene& scene, const RenderRequest& request) override {
    std::vector<bool> culled = triangles_culled_by_near_rule(scene, request.rules.near_plane);
    if (!trace_ || culled != culled_) {
      const auto start = std::chrono::steady_clock::now();
      trace_ = std::make_unique<TraceScene>(build_trace_scene(scene, culled));
      trace_->build_ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
              .count();
      culled_ = std::move(culled);
      ++counts_.geometry_builds;
    } else {
      trace_->reused = true;
    }
    return trace_image(scene, *trace_, request, report_);
  }

  std::unique_ptr<TraceScene> trace_;
  std::vector<bool> culled_;  // the near rule's dropped triangles trace_ was built without
};

}  // namespace

const PipelineCapabilities& cpu_ray_capabilities() {
  // A ray through each pixel centre is GL's coverage; the nearest hit is the nearest 1/|z|; rays
  // start from the notes' camera (2.3, 3.4). Lines are not traced (no wireframe), so either
  // lines value leaves the picture alone. The rest is cpu-raster's shading code.
  static const PipelineCapabilities capabilities = {
      .pipeline = "cpu-ray",
      .description = "the notes' ray caster (section 4) with the same lighting; --shadows",
      .wireframe = false,
      .wireframe_limit = "cpu-ray casts rays at triangles and draws no wireframe; use cpu-raster",
      .shadows = true,
      .rules = RuleSupport()
                   .only(Coverage::pixel_centre)
                   .any(RuleId::interpolation)  // hit weights, or the screen's (affine)
                   .any(RuleId::near_plane)     // triangles left out, or rays from GL's near plane
                   .only(DepthRule::inverse_z)
                   .any(RuleId::faces)  // back-facing hits passed through
                   .any(RuleId::specular)
                   .any(RuleId::falloff)
                   .any(RuleId::ambient)
                   .any(RuleId::colour_out)
                   .any(RuleId::texture)
                   .any(RuleId::lines)
                   .any(RuleId::flat)
                   .only(Transform::notes)
                   .any(RuleId::intersect),
  };
  return capabilities;
}

std::unique_ptr<Renderer> make_cpu_ray_renderer() { return std::make_unique<CpuRayRenderer>(); }

}  // namespace pipediff
