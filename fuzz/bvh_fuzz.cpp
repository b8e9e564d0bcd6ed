// The BVH built on the triangles of a fuzzed OBJ and traced: camera rays one at a time and in
// packets, and shadow rays, from around the model's bounds. Every hit must lie within the ray's
// interval; a crash, a NaN index or an out-of-bounds read is a finding.
#include <cmath>
#include <cstdlib>
#include <vector>

#include "fuzz_support.h"
#include "raytrace/bvh.h"
#include "raytrace/ray_packet.h"
#include "scene/obj_loader.h"
#include "scene/scene_info.h"

namespace {

void check(bool ok) {
  if (!ok) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace pipediff;
  fuzz::expect_input_error_or_success([&] {
    Scene scene;
    const int mesh = load_obj_from_string(fuzz::as_text(data, size), "fuzz.obj",
                                          "/nonexistent-pipediff-fuzz", scene);
    const Mesh& m = scene.meshes[mesh];
    std::vector<TriangleVertices> triangles;
    for (const Triangle& t : m.triangles) {
      triangles.push_back({m.positions[t.corners[0].position], m.positions[t.corners[1].position],
                           m.positions[t.corners[2].position]});
    }
    BvhOptions options;
    options.parallel_threshold = 1u << 30;  // one thread: libFuzzer runs one input at a time
    const Bvh bvh = build_bvh(triangles, options);
    const Bounds bounds = scene_stats(scene).bounds;
    const glm::vec3 lo = bounds.empty ? glm::vec3(-1) : bounds.min,
                    hi = bounds.empty ? glm::vec3(1) : bounds.max;
    const glm::vec3 centre = 0.5f * lo + 0.5f * hi, size3 = hi - lo;
    RayPacket packet;
    for (int k = 0; k < RayPacket::size; ++k) {
      // From outside the box towards points across it: a 4 x 4 fan of rays.
      const glm::vec3 origin = centre + glm::vec3(0.0f, 0.0f, 2.0f) * size3 + glm::vec3(0, 0, 1);
      const glm::vec3 target =
          lo + size3 * glm::vec3((k % 4 + 0.5f) / 4.0f, (k / 4 + 0.5f) / 4.0f, 0.5f);
      packet.set(packet.count++, {origin, target - origin});
    }
    const PacketHits hits = closest_hits(bvh, packet, INFINITY, 0.0f);
    for (int k = 0; k < packet.count; ++k) {
      const Ray ray = packet.ray(k);
      const auto single = bvh.closest_hit(ray, INFINITY, IntersectMethod::moller_trumbore, 0.0f);
      const auto notes = bvh.closest_hit(ray, INFINITY, IntersectMethod::notes, 0.0f);
      check(single.has_value() == hits[k].has_value());
      if (single) {
        check(single->t == hits[k]->t && single->triangle == hits[k]->triangle);
        check(single->t >= 0.0f && single->triangle >= 0 &&
              single->triangle < int(triangles.size()));
      }
      if (notes) check(notes->triangle >= 0 && notes->triangle < int(triangles.size()));
      bvh.any_hit(ray, 1.0f, 1e-4f);
    }
  });
  return 0;
}
