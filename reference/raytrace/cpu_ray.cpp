// cpu-ray: camera rays, the nearest hit, shading and shadows.
#include "raytrace/cpu_ray.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <glm/geometric.hpp>

#include "base/error.h"
#include "pipeline/depth_range.h"
#include "pipeline/near_cull.h"
#include "pipeline/projection.h"
#include "raytrace/bvh.h"
#include "raytrace/ray_packet.h"
#include "raytrace/ray_shadows.h"
#include "raytrace/triangle_cache.h"
#include "scene/camera.h"
#include "scene/scene_info.h"
#include "shading/surface_shading.h"

namespace pipediff {
namespace {

// notes 3.4 run backwards. The projection puts camera-space (x, y, z) at u = f x / (f + |z|) on
// an image plane through the camera position, seen from a centre of projection f behind it.
// Pixel (x, y), an integer at a pixel's centre with y down, is the plane point
// u = (x - cx) / ppu, v = (cy - y) / ppu; the ray leaves it pointing away from the centre of
// projection, so every hit (t > 0) lies in front of the camera (z < 0), where cpu-raster draws:
//   origin = position + R (u, v, 0),  direction = R (u, v, -f)  (R: the camera's orientation).
// Here for the pixels [x0, x1) x [y0, y1) of a block (at most 4 wide), row by row. R (u, v, w)
// is (R0 u + R1 v) + R2 w, as glm multiplies it; R0 u depends on the column alone and R1 v on
// the row alone, so each is worked out once per column or row and the sums stay the same.
void camera_rays(const Camera& camera, const ImagePlane& plane, int x0, int y0, int x1, int y1,
                 RayPacket& packet) {
  const glm::mat3& r = camera.orientation;
  const glm::vec3 on_plane = r[2] * 0.0f, inwards = r[2] * -plane.focal_length;
  std::array<glm::vec3, 4> across;  // R0 u, by column
  for (int x = x0; x < x1; ++x)
    across[x - x0] = r[0] * ((float(x) - plane.centre.x) / plane.pixels_per_unit);
  for (int y = y0; y < y1; ++y) {
    const glm::vec3 up = r[1] * ((plane.centre.y - float(y)) / plane.pixels_per_unit);
    for (int x = x0; x < x1; ++x) {
      const glm::vec3 in_plane = across[x - x0] + up;
      packet.set(packet.count++, {camera.position + (in_plane + on_plane), in_plane + inwards});
    }
  }
}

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
  float scene_size = 1.0f;  // the diagonal of the scene's bounds, which scale shadow rays
  double build_ms = 0.0;    // scene to BVH
  bool reused = false;      // by a render after the one that built it
};

// Every triangle the near rule keeps (`culled`: near_cull.h, by scene-wide index).
TraceScene build_trace_scene(const Scene& scene, const std::vector<bool>& culled, int threads) {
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
  // Subtrees of more than a thread's share of the triangles (4096 at least) build on threads of
  // their own, as the largest always do: the same tree (bvh.h), sooner.
  BvhOptions options;
  if (threads > 1)
    options.parallel_threshold = std::min(
        options.parallel_threshold, std::max(std::uint32_t(triangles.size() / threads), 4096u));
  trace.bvh = build_bvh(triangles, options);
  const SceneStats stats = scene_stats(scene);
  if (!stats.bounds.empty)
    trace.scene_size = std::max(glm::length(stats.bounds.max - stats.bounds.min), 1e-6f);
  return trace;
}

// A triangle projected to the screen: corner 1 and the edges to corners 2 and 3, in pixels.
struct ScreenTriangle {
  glm::vec2 q0{0.0f}, e1{0.0f}, e2{0.0f};
  float area = 0.0f;  // twice the signed area
};
ScreenTriangle screen_triangle(const Scene& scene, const ImagePlane& plane,
                               const TriangleVertices& p) {
  glm::vec2 q[3];
  for (int k = 0; k < 3; ++k) q[k] = project_to_pixel(world_to_camera(scene.camera, p[k]), plane);
  const glm::vec2 e1 = q[1] - q[0], e2 = q[2] - q[0];
  return {q[0], e1, e2, e1.x * e2.y - e1.y * e2.x};
}

// Screen-space weights of pixel (x, y) for corners k = 1, 2: the notes' affine interpolation,
// what the rakes would give at that pixel.
bool screen_weights(const ScreenTriangle& s, int x, int y, float& b1, float& b2) {
  if (s.area == 0.0f) return false;
  const glm::vec2 d = glm::vec2(x, y) - s.q0;
  b1 = (d.x * s.e2.y - d.y * s.e2.x) / s.area;
  b2 = (s.e1.x * d.y - s.e1.y * d.x) / s.area;
  return true;
}

// What the pixels that hit one triangle share (triangle_cache.h): its corners lit, and its
// place on the screen under affine interpolation.
struct TriangleAtPixels {
  ShadedTriangle shaded;
  ScreenTriangle screen;
};

// One picture of the scene through the rays and the BVH of `trace`.
// `traced` hears the fraction of the image's tiles done, from the threads that trace them.
Frame trace_image(const Scene& scene, const TraceScene& trace, const RenderRequest& request,
                  int threads, const std::function<void(double)>& traced, std::string& report) {
  using clock = std::chrono::steady_clock;
  const auto built = clock::now();

  const PipelineRules& rules = request.rules;
  const ImagePlane plane = image_plane(scene.camera, request.width, request.height);
  const float scene_size = trace.scene_size;
  const float light_radius =
      request.shadows.light_radius > 0.0f ? request.shadows.light_radius : 0.02f * scene_size;
  const RayShadows shadows(trace.bvh, scene.lights, request.shadows.samples, light_radius,
                           1e-4f * scene_size);
  LightingModel lighting = world_lighting(scene, rules);
  if (request.shadows.enabled) lighting.visibility = &shadows;
  const IntersectMethod method = rules.intersect == Intersect::notes
                                     ? IntersectMethod::notes
                                     : IntersectMethod::moller_trumbore;
  const bool affine = rules.interpolation == Interpolation::affine;

  Frame frame(request.width, request.height, to_rgba8_truncate(scene.settings.background), 0.0f);

  // A camera ray is at z = -t f, so GL's near plane (depth_range.h) is t = near / f.
  const float t_start = rules.near_plane == NearPlane::clip
                            ? scene_depth_range(scene).near_distance / scene.camera.focal_length
                            : default_t_min;
  // A pixel's camera ray at its nearest front-facing hit (back faces are passed through when
  // culled), with what shading it needs: the triangle's corners lit as cpu-raster lights them
  // (once per triangle and thread: Worker::triangles), interpolated to the hit.
  struct SurfaceHit {
    Surface surface;
    Varyings v;
    glm::vec3 point;  // world space
    std::uint32_t id;
  };
  // Per thread: the triangles met so far; with shadows, the corners' lighting through the
  // answers kept by question (KeptShadows) and, under Phong, the pixels' through each block's
  // shadow rays traced together (BlockShadows).
  struct Worker {
    TriangleCache<TriangleAtPixels> triangles;
    std::optional<KeptShadows> kept_shadows;
    std::optional<BlockShadows> block_shadows;
    LightingModel corner_lighting, pixel_lighting;
  };
  auto surface_hit = [&](Worker& worker, int x, int y, const Ray& ray,
                         const Hit& first_hit) -> std::optional<SurfaceHit> {
    float t_min = t_start;
    std::optional<Hit> hit;
    const TraceScene::Source* source = nullptr;
    for (int layer = 0; layer < 64; ++layer) {
      hit = layer == 0 ? first_hit : trace.bvh.closest_hit(ray, INFINITY, method, t_min);
      if (!hit) return std::nullopt;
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
    if (!hit) return std::nullopt;
    const TriangleAtPixels& triangle = worker.triangles.get(std::uint32_t(hit->triangle), [&] {
      const Mesh& mesh = scene.meshes[scene.instances[source->instance].mesh];
      const WorldMesh& world = trace.worlds[source->instance];
      TriangleAtPixels t;
      t.shaded = shade_triangle(scene, worker.corner_lighting, rules, request.shading, mesh, world,
                                *source->triangle);
      if (affine) t.screen = screen_triangle(scene, plane, t.shaded.positions);
      return t;
    });
    const ShadedTriangle& shaded = triangle.shaded;
    // notes 4: the hit is p1 + u e1 + v e2, so (u, v) are the weights of corners 2 and 3; in
    // world space they are the perspective-correct weights. Affine takes the screen's instead.
    float b1 = hit->u, b2 = hit->v;
    if (affine) {
      float s1, s2;
      if (screen_weights(triangle.screen, x, y, s1, s2)) b1 = s1, b2 = s2;
    }
    const Varyings first = b2 < 1.0f ? lerp(shaded.corners[0], shaded.corners[1], b1 / (1.0f - b2))
                                     : shaded.corners[0];
    return SurfaceHit{shaded.surface, lerp(first, shaded.corners[2], b2),
                      ray.origin + hit->t * ray.direction, source->id};
  };

  // The pixel's colour, depth and primitive: the point between the corners shaded.
  auto shade_pixel = [&](const LightingModel& pixel_lighting, int x, int y, const SurfaceHit& s) {
    const glm::vec3 colour = shade_point(scene, pixel_lighting, rules, s.surface, s.v);
    const std::size_t i = frame.index(x, y);
    frame.colour[i] = rules.colour_out == ColourOut::clamp_round_even ? to_rgba8_round_even(colour)
                                                                      : to_rgba8_truncate(colour);
    frame.depth[i] = 1.0f / std::abs(world_to_camera(scene.camera, s.point).z);
    frame.primitive[i] = s.id;
  };

  // Pixels [x0, x1) x [y0, y1), at most 4 x 4: their camera rays' first hits go through the BVH
  // together as one packet (ray_packet.h: the hits closest_hit gives, found for less); a miss
  // leaves the background.
  auto trace_block = [&](Worker& worker, int x0, int y0, int x1, int y1) {
    RayPacket packet;
    camera_rays(scene.camera, plane, x0, y0, x1, y1, packet);
    const PacketHits hits = closest_hits(trace.bvh, packet, INFINITY, method, t_start);
    if (std::none_of(hits.begin(), hits.end(), [](const auto& hit) { return hit.has_value(); }))
      return;
    std::array<std::optional<SurfaceHit>, RayPacket::size> surfaces;
    for (int y = y0, k = 0; y < y1; ++y)
      for (int x = x0; x < x1; ++x, ++k)
        if (hits[k]) surfaces[k] = surface_hit(worker, x, y, packet.ray(k), *hits[k]);
    BlockShadows* block_shadows = worker.block_shadows ? &*worker.block_shadows : nullptr;
    if (block_shadows) {
      // The questions shade_point's light_point will ask: the point and its unit normal.
      block_shadows->clear();
      for (int k = 0; k < packet.count; ++k)
        if (surfaces[k] && surfaces[k]->surface.lit_per_pixel)
          block_shadows->ask(k, surfaces[k]->v.world, glm::normalize(surfaces[k]->v.normal));
      block_shadows->answer();
    }
    for (int y = y0, k = 0; y < y1; ++y)
      for (int x = x0; x < x1; ++x, ++k) {
        if (!surfaces[k]) continue;
        if (block_shadows) block_shadows->at(k);
        shade_pixel(worker.pixel_lighting, x, y, *surfaces[k]);
      }
  };

  // Tiles of 16 x 16 pixels handed to the threads in turn: neighbouring rays share BVH nodes.
  constexpr int tile = 16;
  const int tiles_x = (request.width + tile - 1) / tile,
            tiles_y = (request.height + tile - 1) / tile;
  std::atomic<int> next_tile{0}, tiles_done{0};
  auto work = [&] {
    Worker worker;
    worker.corner_lighting = worker.pixel_lighting = lighting;
    if (lighting.visibility && request.shading == Shading::gouraud) {
      worker.kept_shadows.emplace(shadows);
      worker.corner_lighting.visibility = &*worker.kept_shadows;
    }
    if (lighting.visibility && request.shading == Shading::phong) {
      worker.block_shadows.emplace(shadows, scene.lights.size());
      worker.pixel_lighting.visibility = &*worker.block_shadows;
    }
    for (int t; (t = next_tile++) < tiles_x * tiles_y;) {
      const int x0 = (t % tiles_x) * tile, y0 = (t / tiles_x) * tile;
      for (int by = y0; by < std::min(y0 + tile, request.height); by += 4)
        for (int bx = x0; bx < std::min(x0 + tile, request.width); bx += 4)
          trace_block(worker, bx, by, std::min(bx + 4, request.width),
                      std::min(by + 4, request.height));
      traced(double(++tiles_done) / double(tiles_x * tiles_y));
    }
  };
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
  explicit CpuRayRenderer(int threads) : Renderer(cpu_ray_capabilities()), threads_(threads) {}

 private:
  void on_load(const Scene&) override { trace_.reset(); }

  Frame draw(const Scene& scene, const RenderRequest& request) override {
    std::vector<bool> culled = triangles_culled_by_near_rule(scene, request.rules.near_plane);
    if (!trace_ || culled != culled_) {
      const auto start = std::chrono::steady_clock::now();
      report_progress("building the BVH", -1.0);
      trace_ = std::make_unique<TraceScene>(build_trace_scene(scene, culled, threads_));
      trace_->build_ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
              .count();
      culled_ = std::move(culled);
      ++counts_.geometry_builds;
    } else {
      trace_->reused = true;
    }
    return trace_image(
        scene, *trace_, request, threads_,
        [this](double fraction) { report_progress("tracing", fraction); }, report_);
  }

  std::unique_ptr<TraceScene> trace_;
  std::vector<bool> culled_;  // the near rule's dropped triangles trace_ was built without
  int threads_;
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
      .lines_and_points = false,
      .lines_and_points_limit =
          "cpu-ray casts rays at triangles only; cpu-raster, gl-shader and gl-fixed draw them",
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

std::unique_ptr<Renderer> make_cpu_ray_renderer(int threads) {
  return std::make_unique<CpuRayRenderer>(threads);
}

}  // namespace pipediff
