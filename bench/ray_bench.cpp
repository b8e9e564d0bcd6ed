// Primary-ray throughput of the cpu-ray BVH beside Embree 3 on the same rays, in the same run:
// one ray through each pixel centre of the scene's camera (notes 3.4 inverted), closest hit,
// 2 threads taking rows from an atomic counter; single rays and 16-ray packets (4 x 4 pixels)
// on both sides. Embree is only the reference point here.
// Then whole frames through the cpu-ray renderer (the camera rays, shading and shadows of
// `pipediff render -v`), and scaling: the bunny subdivided to about 15k, 60k, 235k and 940k
// triangles.
//
// Usage: pipediff_ray_bench [--reps N] [--size W H] [--no-scaling] [SCENE...]
// SCENE is anything load_scene takes (a built-in name, a .json, a bare .obj); the default is
// cornell and third_party/models/bunny-58k.obj (scripts/setup.sh makes the models).
// Every figure is the median of N repetitions (default 7); tracers take turns within each
// repetition, so drift in the machine's speed falls on all of them alike.
#include <algorithm>
#include <atomic>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <limits>
#include <string>
#include <thread>
#include <vector>

#include <embree3/rtcore.h>
#include <glm/geometric.hpp>

#include "base/error.h"
#include "pipeline/capabilities.h"
#include "pipeline/render_request.h"
#include "raytrace/bvh.h"
#include "raytrace/cpu_ray.h"
#include "raytrace/ray_packet.h"
#include "raytrace/world_triangles.h"
#include "scene/scene_file.h"

using namespace pipediff;

namespace {

constexpr float infinity = std::numeric_limits<float>::infinity();
constexpr int threads = 2;

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Each triangle into four at its edges' midpoints, as scripts/bunny_to_obj.js makes
// bunny-58k.obj from bunny.obj: the same surface with four times the triangles.
std::vector<TriangleVertices> subdivide(const std::vector<TriangleVertices>& in) {
  std::vector<TriangleVertices> out;
  out.reserve(4 * in.size());
  for (const auto& [a, b, c] : in) {
    const glm::vec3 ab = 0.5f * (a + b), bc = 0.5f * (b + c), ca = 0.5f * (c + a);
    out.push_back({a, ab, ca});
    out.push_back({ab, b, bc});
    out.push_back({ca, bc, c});
    out.push_back({ab, bc, ca});
  }
  return out;
}

// The notes' projection (3.4, raster/projection.cpp) maps camera-space (x, y, z), z < 0, to
// image-plane (u, v) = f (x, y) / (f - z) and then to pixel (W/2 + ppu u, H/2 - ppu v), integer
// pixel coordinates being pixel centres. Every point projecting to (u, v) lies on the line from
// camera-space (0, 0, f) through (u, v, 0): the ray starts f behind the camera position (along
// forward, which points from the scene into the camera) with direction (u, v, -f). cpu-ray's
// renderer has its own copy of this; the bench keeps one so it needs nothing else from it.
struct PrimaryRays {
  glm::vec3 origin, right, up, forward;
  float focal_length, pixels_per_unit, centre_x, centre_y;
  PrimaryRays(const Camera& camera, int width, int height)
      : origin(camera.position + camera.focal_length * camera.orientation[2]),
        right(camera.orientation[0]),
        up(camera.orientation[1]),
        forward(camera.orientation[2]),
        focal_length(camera.focal_length),
        pixels_per_unit(float(height) / camera.plane_height),  // camera.h: pixels_per_unit
        centre_x(float(width) / 2.0f),
        centre_y(float(height) / 2.0f) {}
  Ray operator()(int px, int py) const {
    const float u = (float(px) - centre_x) / pixels_per_unit;
    const float v = -(float(py) - centre_y) / pixels_per_unit;
    return {origin, u * right + v * up - focal_length * forward};
  }
};

// A frame's result: t of the closest hit per pixel (infinity for a miss), row-major.
struct Frame {
  int width = 0, height = 0;
  std::vector<float> t;
};

// Rows `band` at a time from an atomic counter, over `threads` std::threads; trace_band(y0, y1)
// fills rows [y0, y1).
double run_threads(int height, int band, const std::function<void(int, int)>& trace_band) {
  std::atomic<int> next{0};
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::thread> pool;
  for (int k = 0; k < threads; ++k)
    pool.emplace_back([&] {
      for (int y; (y = next.fetch_add(band)) < height;) trace_band(y, std::min(height, y + band));
    });
  for (std::thread& t : pool) t.join();
  return seconds_since(start);
}

struct Tracer {
  std::string name;
  std::function<double(const PrimaryRays&, Frame&)> trace_frame;  // returns seconds
};

Tracer pipediff_tracer(const Bvh& bvh, IntersectMethod method, const char* name) {
  return {name, [&bvh, method](const PrimaryRays& rays, Frame& f) {
            return run_threads(f.height, 1, [&](int y0, int y1) {
              for (int y = y0; y < y1; ++y)
                for (int x = 0; x < f.width; ++x) {
                  const auto hit = bvh.closest_hit(rays(x, y), infinity, method, default_t_min);
                  f.t[std::size_t(y) * f.width + x] = hit ? hit->t : infinity;
                }
            });
          }};
}

// closest_hits on packets of 4 x 4 pixels (ray_packet.h), bands of four rows as Embree's
// rtcIntersect16 gets them.
Tracer pipediff_packet_tracer(const Bvh& bvh, IntersectMethod method, const char* name) {
  return {name, [&bvh, method](const PrimaryRays& rays, Frame& f) {
            return run_threads(f.height, 4, [&](int y0, int y1) {
              for (int x0 = 0; x0 < f.width; x0 += 4) {
                RayPacket packet;
                int lane_x[RayPacket::size], lane_y[RayPacket::size];
                for (int y = y0; y < y1; ++y)
                  for (int x = x0; x < std::min(f.width, x0 + 4); ++x) {
                    lane_x[packet.count] = x, lane_y[packet.count] = y;
                    packet.set(packet.count++, rays(x, y));
                  }
                const PacketHits hits = closest_hits(bvh, packet, infinity, method, default_t_min);
                for (int k = 0; k < packet.count; ++k)
                  f.t[std::size_t(lane_y[k]) * f.width + lane_x[k]] =
                      hits[k] ? hits[k]->t : infinity;
              }
            });
          }};
}

// How often a ray leaves its packet (wants another child order), and how often it is at last
// traced alone (ray_packet.cpp).
PacketStats packet_split(const Bvh& bvh, const PrimaryRays& rays, int width, int height) {
  PacketStats& stats = packet_stats();
  stats = {};
  for (int y0 = 0; y0 < height; y0 += 4)
    for (int x0 = 0; x0 < width; x0 += 4) {
      RayPacket packet;
      for (int y = y0; y < std::min(height, y0 + 4); ++y)
        for (int x = x0; x < std::min(width, x0 + 4); ++x) packet.set(packet.count++, rays(x, y));
      closest_hits(bvh, packet, infinity, default_t_min);
    }
  return stats;
}

// Embree 3: one triangle geometry with the same world-space triangles, default build quality;
// its build threads are capped at the bench's two. Bytes come from its memory monitor.
class EmbreeScene {
 public:
  explicit EmbreeScene(const std::vector<TriangleVertices>& triangles) {
    device_ = rtcNewDevice("threads=2");
    if (!device_) throw std::runtime_error("rtcNewDevice failed");
    rtcSetDeviceMemoryMonitorFunction(
        device_,
        [](void* user, ssize_t bytes, bool) {
          *static_cast<std::atomic<long long>*>(user) += bytes;
          return true;
        },
        &bytes_);
    const auto start = std::chrono::steady_clock::now();
    scene_ = rtcNewScene(device_);
    RTCGeometry geometry = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
    const std::size_t n = triangles.size();
    auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
        geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), 3 * n));
    auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
        geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), n));
    for (std::size_t i = 0; i < n; ++i)
      for (int k = 0; k < 3; ++k) {
        for (int a = 0; a < 3; ++a) vertices[9 * i + 3 * k + a] = triangles[i][k][a];
        indices[3 * i + k] = unsigned(3 * i + k);
      }
    rtcCommitGeometry(geometry);
    rtcAttachGeometry(scene_, geometry);
    rtcReleaseGeometry(geometry);
    rtcCommitScene(scene_);
    build_ms = 1e3 * seconds_since(start);
  }
  ~EmbreeScene() {
    rtcReleaseScene(scene_);
    rtcReleaseDevice(device_);
  }
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  double build_ms = 0.0;
  long long bytes() const { return bytes_; }  // everything the device holds, buffers included

  Tracer single() const {
    return {"embree rtcIntersect1", [this](const PrimaryRays& rays, Frame& f) {
              return run_threads(f.height, 1, [&](int y0, int y1) {
                RTCIntersectContext context;
                rtcInitIntersectContext(&context);
                for (int y = y0; y < y1; ++y)
                  for (int x = 0; x < f.width; ++x) {
                    RTCRayHit rh = embree_ray(rays(x, y));
                    rtcIntersect1(scene_, &context, &rh);
                    f.t[std::size_t(y) * f.width + x] =
                        rh.hit.geomID == RTC_INVALID_GEOMETRY_ID ? infinity : rh.ray.tfar;
                  }
              });
            }};
  }

  // Packets of 4 x 4 pixels, so the rows go out in bands of four.
  Tracer packets() const {
    return {"embree rtcIntersect16", [this](const PrimaryRays& rays, Frame& f) {
              return run_threads(f.height, 4, [&](int y0, int y1) {
                RTCIntersectContext context;
                rtcInitIntersectContext(&context);
                for (int x0 = 0; x0 < f.width; x0 += 4) {
                  alignas(64) RTCRayHit16 rh;
                  alignas(64) int valid[16];
                  for (int k = 0; k < 16; ++k) {
                    const int x = x0 + k % 4, y = y0 + k / 4;
                    valid[k] = x < f.width && y < y1 ? -1 : 0;
                    const Ray r = rays(x, y);
                    rh.ray.org_x[k] = r.origin.x, rh.ray.org_y[k] = r.origin.y;
                    rh.ray.org_z[k] = r.origin.z;
                    rh.ray.dir_x[k] = r.direction.x, rh.ray.dir_y[k] = r.direction.y;
                    rh.ray.dir_z[k] = r.direction.z;
                    rh.ray.tnear[k] = default_t_min, rh.ray.tfar[k] = infinity;
                    rh.ray.time[k] = 0.0f, rh.ray.mask[k] = ~0u, rh.ray.id[k] = 0;
                    rh.ray.flags[k] = 0;
                    rh.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
                    rh.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
                  }
                  rtcIntersect16(valid, scene_, &context, &rh);
                  for (int k = 0; k < 16; ++k)
                    if (valid[k]) {
                      const int x = x0 + k % 4, y = y0 + k / 4;
                      f.t[std::size_t(y) * f.width + x] =
                          rh.hit.geomID[k] == RTC_INVALID_GEOMETRY_ID ? infinity : rh.ray.tfar[k];
                    }
                }
              });
            }};
  }

 private:
  static RTCRayHit embree_ray(const Ray& r) {
    RTCRayHit rh{};
    rh.ray.org_x = r.origin.x, rh.ray.org_y = r.origin.y, rh.ray.org_z = r.origin.z;
    rh.ray.dir_x = r.direction.x, rh.ray.dir_y = r.direction.y, rh.ray.dir_z = r.direction.z;
    rh.ray.tnear = default_t_min;
    rh.ray.tfar = infinity;
    rh.ray.mask = ~0u;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    return rh;
  }

  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
  std::atomic<long long> bytes_{0};
};

// Hit/miss agreement over all rays, and |t difference| over the rays both hit. A ray through a
// silhouette edge can hit the near surface in one tracer and slip past to the far one in the
// other: those (relative difference over 1e-3) are counted apart.
void print_agreement(const char* name, const Frame& a, const Frame& b) {
  std::size_t agree = 0, both = 0, other_surface = 0;
  double sum_dt = 0.0, sum_rel = 0.0, max_rel = 0.0;
  for (std::size_t i = 0; i < a.t.size(); ++i) {
    const bool ha = a.t[i] != infinity, hb = b.t[i] != infinity;
    agree += ha == hb;
    if (ha && hb) {
      ++both;
      const double dt = std::abs(double(a.t[i]) - double(b.t[i]));
      sum_dt += dt;
      sum_rel += dt / double(b.t[i]);
      max_rel = std::max(max_rel, dt / double(b.t[i]));
      other_surface += dt > 1e-3 * double(b.t[i]);
    }
  }
  std::printf(
      "  %-34s hit/miss agree on %.4f%% of rays (%zu differ); over %zu common hits mean |dt| "
      "%.3g (relative %.3g, max %.3g; %zu over 1e-3)\n",
      name, 100.0 * double(agree) / double(a.t.size()), a.t.size() - agree, both,
      both ? sum_dt / double(both) : 0.0, both ? sum_rel / double(both) : 0.0, max_rel,
      other_surface);
}

double hit_fraction(const Frame& f) {
  return double(std::count_if(f.t.begin(), f.t.end(), [](float t) { return t != infinity; })) /
         double(f.t.size());
}

// Seconds per frame, seconds[tracer][repetition]. The tracers take turns within a repetition,
// so a ratio is taken per repetition (the two frames ran moments apart, under the same load)
// and its median reported: steadier than a ratio of medians on a shared machine.
struct Timings {
  std::vector<std::vector<double>> seconds;
  double median_seconds(std::size_t i) const { return median(seconds[i]); }
  // Rate of tracer i over the rate of tracer reference: median, lowest and highest.
  std::array<double, 3> rate_ratio(std::size_t i, std::size_t reference) const {
    std::vector<double> r;
    for (std::size_t k = 0; k < seconds[i].size(); ++k)
      r.push_back(seconds[reference][k] / seconds[i][k]);
    return {median(r), *std::min_element(r.begin(), r.end()),
            *std::max_element(r.begin(), r.end())};
  }
};

// Runs the tracers in turn `reps` times, keeping each tracer's last frame for the agreement
// check.
Timings time_tracers(const std::vector<Tracer>& tracers, const PrimaryRays& rays, int width,
                     int height, int reps, std::vector<Frame>& frames) {
  frames.assign(tracers.size(),
                Frame{width, height, std::vector<float>(std::size_t(width) * std::size_t(height))});
  Timings timings{std::vector<std::vector<double>>(tracers.size())};
  for (int r = 0; r < reps; ++r)
    for (std::size_t i = 0; i < tracers.size(); ++i)
      timings.seconds[i].push_back(tracers[i].trace_frame(rays, frames[i]));
  return timings;
}

void bench_scene(const std::string& spec, int width, int height, int reps) {
  const Scene scene = load_scene(spec);
  const std::vector<TriangleVertices> triangles = world_triangles(scene);
  const Bvh bvh = build_bvh(triangles);
  const EmbreeScene embree(triangles);
  const BvhStats& s = bvh.stats;
  std::printf(
      "\n%s: %zu triangles, %dx%d primary rays, %d threads, median of %d\n"
      "  BVH %d nodes, depth %d, %.2f MiB, built in %.1f ms; Embree built in %.1f ms\n",
      spec.c_str(), triangles.size(), width, height, threads, reps, s.nodes, s.max_depth,
      double(s.bytes) / (1 << 20), s.build_ms, embree.build_ms);

  const std::vector<Tracer> tracers = {
      pipediff_tracer(bvh, IntersectMethod::moller_trumbore, "pipediff closest_hit, M-T"),
      pipediff_tracer(bvh, IntersectMethod::notes, "pipediff closest_hit, notes"),
      embree.single(),
      embree.packets(),
      pipediff_packet_tracer(bvh, IntersectMethod::moller_trumbore, "pipediff packets (4x4), M-T"),
      pipediff_packet_tracer(bvh, IntersectMethod::notes, "pipediff packets (4x4), notes")};
  std::vector<Frame> frames;
  const PrimaryRays primary(scene.camera, width, height);
  const Timings timings = time_tracers(tracers, primary, width, height, reps, frames);
  const double rays = double(width) * double(height);
  std::printf("  %-28s %9s %9s %7s   %-28s %s\n", "tracer", "Mrays/s", "ms/frame", "hit %",
              "rate / Intersect1 (low-high)", "rate / closest_hit M-T (low-high)");
  for (std::size_t i = 0; i < tracers.size(); ++i) {
    const double t = timings.median_seconds(i);
    const auto [ratio, lowest, highest] = timings.rate_ratio(i, 2);
    const auto [own, own_lowest, own_highest] = timings.rate_ratio(i, 0);
    char versus_embree[64];
    std::snprintf(versus_embree, sizeof versus_embree, "%.3f (%.3f-%.3f)", ratio, lowest, highest);
    std::printf("  %-28s %9.2f %9.1f %7.2f   %-28s %.3f (%.3f-%.3f)\n", tracers[i].name.c_str(),
                rays / t * 1e-6, t * 1e3, 100.0 * hit_fraction(frames[i]), versus_embree, own,
                own_lowest, own_highest);
  }
  auto same_t = [&](std::size_t a, std::size_t b) {
    std::size_t same = 0;
    for (std::size_t i = 0; i < frames[a].t.size(); ++i)
      same += std::bit_cast<std::uint32_t>(frames[a].t[i]) ==
              std::bit_cast<std::uint32_t>(frames[b].t[i]);
    return same;
  };
  const PacketStats split = packet_split(bvh, primary, width, height);
  std::printf(
      "  pipediff packets vs closest_hit: the same t, bit for bit, on %zu (M-T) and %zu (notes) "
      "of %zu rays; %.2f%% of rays left their packet, %.2f%% were traced alone\n",
      same_t(4, 0), same_t(5, 1), frames[0].t.size(),
      100.0 * double(split.left_packet) / double(split.rays),
      100.0 * double(split.traced_alone) / double(split.rays));
  print_agreement("pipediff M-T vs embree Intersect1:", frames[0], frames[2]);
  print_agreement("pipediff notes vs embree Intersect1:", frames[1], frames[2]);
  print_agreement("embree Intersect16 vs Intersect1:", frames[3], frames[2]);
}

// Whole frames through the cpu-ray renderer, loaded once so that its BVH is kept (as the -v
// line's rays/s leaves the build out): camera-ray packets, the nearest front hit, shading and
// shadows, on the bench's threads. The gap to the packet tracer above is what the renderer adds.
void bench_renderer(const std::string& spec, int width, int height, int reps) {
  const Scene scene = load_scene(spec);
  const auto renderer = make_cpu_ray_renderer(threads);
  renderer->load(scene);
  struct Case {
    const char* rules;
    Shading shading;
    bool shadows;
  };
  const Case cases[] = {
      {"notes", Shading::flat, false},  {"notes", Shading::gouraud, false},
      {"notes", Shading::phong, false}, {"notes", Shading::gouraud, true},
      {"notes", Shading::phong, true},  {"gl", Shading::flat, false},
      {"gl", Shading::gouraud, false},  {"gl", Shading::phong, false},
      {"gl", Shading::phong, true},
  };
  std::printf("\n%s through the cpu-ray renderer: %dx%d whole frames, %d threads, median of %d\n",
              spec.c_str(), width, height, threads, reps);
  for (const Case& c : cases) {
    RenderRequest request = request_from_scene(scene);
    request.width = width, request.height = height;
    request.shading = c.shading;
    request.rules = fit_rules(c.rules, cpu_ray_capabilities()).rules;
    request.shadows.enabled = c.shadows;
    renderer->render(request);  // builds the BVH
    std::vector<double> seconds;
    for (int r = 0; r < reps; ++r) {
      const auto start = std::chrono::steady_clock::now();
      renderer->render(request);
      seconds.push_back(seconds_since(start));
    }
    const char* shading = c.shading == Shading::flat      ? "flat"
                          : c.shading == Shading::gouraud ? "gouraud"
                                                          : "phong";
    std::printf("  --rules %-5s --shading %-7s %-9s %7.2f M camera rays/s %7.1f ms/frame\n",
                c.rules, shading, c.shadows ? "--shadows" : "",
                double(width) * height / median(seconds) * 1e-6, median(seconds) * 1e3);
  }
}

// Build and trace time against size: the bunny subdivided 1 to 4 times, seen by the camera
// load_scene fits to bunny.obj (subdivision keeps the surface, so it frames them all alike).
void bench_scaling(const std::string& bunny, int width, int height, int reps) {
  const Scene scene = load_scene(bunny);
  std::vector<TriangleVertices> triangles = world_triangles(scene);
  const PrimaryRays rays(scene.camera, width, height);
  std::printf(
      "\nscaling: %s subdivided at edge midpoints; %dx%d primary rays, %d threads, median of %d\n"
      "  %10s | %-31s | %-31s | %s\n  %10s | %9s %9s %11s | %9s %9s %11s | (lowest-highest)\n",
      bunny.c_str(), width, height, threads, reps, "", "pipediff (M-T)", "embree rtcIntersect1",
      "pipediff/embree rate", "triangles", "build ms", "MiB", "Mrays/s", "build ms", "MiB",
      "Mrays/s");
  for (int level = 1; level <= 4; ++level) {
    triangles = subdivide(triangles);
    std::vector<double> build_ms, embree_ms;
    long long embree_bytes = 0;
    std::size_t bvh_bytes = 0;
    const int build_reps = std::max(1, std::min(reps, 5));
    for (int r = 0; r < build_reps; ++r) {
      build_ms.push_back(build_bvh(triangles).stats.build_ms);
      const EmbreeScene e(triangles);
      embree_ms.push_back(e.build_ms);
      embree_bytes = e.bytes();
    }
    const Bvh bvh = build_bvh(triangles);
    bvh_bytes = bvh.stats.bytes;
    const EmbreeScene embree(triangles);
    std::vector<Frame> frames;
    const Timings timings = time_tracers(
        {pipediff_tracer(bvh, IntersectMethod::moller_trumbore, "pipediff"), embree.single()}, rays,
        width, height, reps, frames);
    const double mrays = double(width) * double(height) * 1e-6;
    const auto [ratio, lowest, highest] = timings.rate_ratio(0, 1);
    std::printf("  %10zu | %9.1f %9.2f %11.2f | %9.1f %9.2f %11.2f | %.3f (%.3f-%.3f)\n",
                triangles.size(), median(build_ms), double(bvh_bytes) / (1 << 20),
                mrays / timings.median_seconds(0), median(embree_ms),
                double(embree_bytes) / (1 << 20), mrays / timings.median_seconds(1), ratio, lowest,
                highest);
  }
}

}  // namespace

int main(int argc, char** argv) try {
  int width = 1920, height = 1080, reps = 7;
  bool scaling = true;
  std::vector<std::string> scenes;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--reps" && i + 1 < argc) {
      reps = std::max(1, std::atoi(argv[++i]));
    } else if (a == "--size" && i + 2 < argc) {
      width = std::atoi(argv[++i]);
      height = std::atoi(argv[++i]);
      check_image_size(width, height, "--size");
    } else if (a == "--no-scaling") {
      scaling = false;
    } else if (a.starts_with("--")) {
      std::fprintf(stderr, "usage: %s [--reps N] [--size W H] [--no-scaling] [SCENE...]\n",
                   argv[0]);
      return 2;
    } else {
      scenes.push_back(a);
    }
  }
  const std::string models = PIPEDIFF_MODELS_DIR;
  if (scenes.empty()) scenes = {"cornell", models + "/bunny-58k.obj"};
  std::printf("Embree %s, pipediff BVH with default BvhOptions\n", RTC_VERSION_STRING);
  for (const std::string& spec : scenes) bench_scene(spec, width, height, reps);
  for (const std::string& spec : scenes) bench_renderer(spec, width, height, reps);
  if (scaling) bench_scaling(models + "/bunny.obj", width, height, std::max(1, reps / 2));
} catch (const std::exception& e) {
  std::fprintf(stderr, "pipediff_ray_bench: %s\n", e.what());
  return 2;
}
