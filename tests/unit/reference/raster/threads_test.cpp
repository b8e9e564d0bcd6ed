// cpu-raster draws a tile at a time on as many threads as it is given: the picture, the depth and
// the ids must be the same bit for bit on any count, for every kind of primitive and rule set,
// at sizes that leave partial tiles at the right and bottom.
#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "pipeline/capabilities.h"
#include "raster/cpu_raster.h"
#include "render_once.h"
#include "scene/scene_file.h"

using namespace pipediff;

namespace {

Frame draw(const Scene& scene, const RenderRequest& request, int threads) {
  return test::render_once(make_cpu_raster_renderer(threads), scene, request);
}

// The depth compared as bits: a NaN or a signed zero must not pass as equal.
bool same_bits(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

}  // namespace

TEST(CpuRasterThreads, EveryThreadCountDrawsTheSameFrameBitForBit) {
  const std::string bunny = std::string(PIPEDIFF_MODELS_DIR) + "/bunny.obj";
  for (const std::string& spec :
       {std::string("cornell"), std::string("cornell-textured"), std::string("sphere"), bunny}) {
    const Scene scene = load_scene(spec);
    for (const char* rules : {"notes", "gl", "gl,transform=notes", "notes,lines=gl"}) {
      for (const Shading shading : {Shading::flat, Shading::gouraud, Shading::phong}) {
        for (const bool wireframe : {false, true}) {
          RenderRequest request = request_from_scene(scene);
          request.width = 203;  // three tiles and a part across, two and a part down
          request.height = 150;
          request.shading = shading;
          request.wireframe = wireframe;
          request.rules = fit_rules(rules, cpu_raster_capabilities()).rules;
          const Frame one = draw(scene, request, 1);
          for (const int threads : {2, 3, 8}) {
            const Frame many = draw(scene, request, threads);
            const std::string what =
                spec + " " + rules + " shading " + std::to_string(int(shading)) +
                (wireframe ? " wireframe" : "") + " on " + std::to_string(threads) + " threads";
            EXPECT_TRUE(one.colour == many.colour) << what;
            EXPECT_TRUE(same_bits(one.depth, many.depth)) << what;
            EXPECT_TRUE(one.primitive == many.primitive) << what;
          }
        }
      }
    }
  }
}
