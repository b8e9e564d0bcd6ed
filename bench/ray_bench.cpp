// Primary-ray throughput of the cpu-ray BVH: closest hits per second for one ray through each
// pixel centre of a pinhole camera framing an OBJ model, on 1 and 2 threads.
// Usage: pipediff_ray_bench MODEL.obj [WIDTH HEIGHT]. Environment: TRAV, BINS, LEAF set the
// BvhOptions; ONLY=1 runs just closest hits by Möller-Trumbore on one thread. Best of 5 frames.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <glm/geometric.hpp>

#include "raytrace/bvh.h"

using namespace pipediff;

namespace {

// Only `v x y z` and `f i j k ...` (fans; `i/t/n` forms read as i): enough for a benchmark.
std::vector<TriangleVertices> read_obj(const char* path) {
  std::ifstream in(path);
  std::vector<glm::vec3> positions;
  std::vector<TriangleVertices> triangles;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    std::string tag;
    s >> tag;
    if (tag == "v") {
      glm::vec3 p;
      s >> p.x >> p.y >> p.z;
      positions.push_back(p);
    } else if (tag == "f") {
      std::vector<int> corners;
      std::string word;
      while (s >> word) corners.push_back(std::stoi(word) - 1);
      for (std::size_t i = 2; i < corners.size(); ++i)
        triangles.push_back(
            {positions[corners[0]], positions[corners[i - 1]], positions[corners[i]]});
    }
  }
  return triangles;
}

struct Camera {
  glm::vec3 eye, forward, right, up;
  float half_height;  // tan(fov / 2)
};

// Looking down -z at the model's centre, near enough that its bounding box just fills the
// image (the rays that miss are cheap, so a small model would flatter the rate).
Camera frame(std::span<const TriangleVertices> triangles, float aspect) {
  glm::vec3 lo(INFINITY), hi(-INFINITY);
  for (const auto& t : triangles)
    for (const glm::vec3& p : t) lo = glm::min(lo, p), hi = glm::max(hi, p);
  const glm::vec3 centre = (lo + hi) * 0.5f, half = (hi - lo) * 0.5f;
  const float half_height = std::tan(0.5f * 40.0f * 3.14159265f / 180.0f);
  const float distance = std::max(half.y, half.x / aspect) / half_height + half.z;
  return {centre + glm::vec3(0, 0, distance), {0, 0, -1}, {1, 0, 0}, {0, 1, 0}, half_height};
}

struct Result {
  double seconds = 0.0;
  long long hits = 0;
};

template <class Trace>
Result render(int width, int height, int threads, const Camera& camera, Trace trace) {
  std::atomic<int> next_row{0};
  std::atomic<long long> hits{0};
  const float aspect = float(width) / float(height);
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::thread> pool;
  for (int k = 0; k < threads; ++k)
    pool.emplace_back([&] {
      long long local_hits = 0;
      for (int y; (y = next_row.fetch_add(1)) < height;)
        for (int x = 0; x < width; ++x) {
          const float sx = (2.0f * (float(x) + 0.5f) / float(width) - 1.0f) * aspect;
          const float sy = 1.0f - 2.0f * (float(y) + 0.5f) / float(height);
          const glm::vec3 d = glm::normalize(
              camera.forward + camera.half_height * (sx * camera.right + sy * camera.up));
          local_hits += trace(Ray{camera.eye, d});
        }
      hits += local_hits;
    });
  for (std::thread& t : pool) t.join();
  return {std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), hits};
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s MODEL.obj [WIDTH HEIGHT]\n", argv[0]);
    return 2;
  }
  const int width = argc >= 4 ? std::atoi(argv[2]) : 1920;
  const int height = argc >= 4 ? std::atoi(argv[3]) : 1080;
  const std::vector<TriangleVertices> triangles = read_obj(argv[1]);
  BvhOptions options;
  if (const char* e = std::getenv("TRAV")) options.traversal_cost = std::stof(e);
  if (const char* e = std::getenv("BINS")) options.bins = std::atoi(e);
  if (const char* e = std::getenv("LEAF")) options.max_leaf_triangles = std::atoi(e);
  const Bvh bvh = build_bvh(triangles, options);
  const BvhStats& s = bvh.stats;
  std::printf(
      "%zu triangles; BVH: %d nodes, %d leaves (max %d triangles), depth %d, %.1f MiB, "
      "built in %.1f ms\n",
      triangles.size(), s.nodes, s.leaves, s.max_leaf_triangles, s.max_depth,
      double(s.bytes) / (1024.0 * 1024.0), s.build_ms);
  const Camera camera = frame(triangles, float(width) / float(height));
  const double rays = double(width) * double(height);
  struct Variant {
    const char* name;
    IntersectMethod method;
    bool shadow;
  };
  for (const Variant v :
       {Variant{"closest, moller_trumbore", IntersectMethod::moller_trumbore, false},
        Variant{"closest, notes", IntersectMethod::notes, false},
        Variant{"any hit", IntersectMethod::moller_trumbore, true}})
    for (const int threads : {1, 2}) {
      if (std::getenv("ONLY") &&
          (threads != 1 || v.method != IntersectMethod::moller_trumbore || v.shadow))
        continue;
      Result best{INFINITY, 0};
      for (int repeat = 0; repeat < 5; ++repeat) {
        const Result r = render(width, height, threads, camera, [&](const Ray& ray) {
          return v.shadow ? bvh.any_hit(ray, INFINITY)
                          : bvh.closest_hit(ray, INFINITY, v.method).has_value();
        });
        if (r.seconds < best.seconds) best = r;
      }
      std::printf("%-26s %d thread%s: %7.2f Mrays/s (%dx%d in %.3f s, %.1f%% hit)\n", v.name,
                  threads, threads == 1 ? " " : "s", rays / best.seconds * 1e-6, width, height,
                  best.seconds, 100.0 * double(best.hits) / rays);
    }
}
