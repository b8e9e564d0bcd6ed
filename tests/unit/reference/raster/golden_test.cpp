// Golden images: cpu-raster with the notes' rules on the Cornell box, flat, Gouraud and Phong,
// must match images/cornell-*.png pixel for pixel. Any change to the reference shows here; if
// it is intended, regenerate with scripts/update-goldens.sh and review the pictures.
#include <gtest/gtest.h>

#include "image/image.h"
#include "raster/cpu_raster.h"
#include "render_once.h"
#include "scene/scene_file.h"

using namespace pipediff;

namespace {

// One frame through a fresh cpu-raster renderer.
Frame render_cpu_raster(const Scene& scene, const RenderRequest& request) {
  return test::render_once(make_cpu_raster_renderer(2), scene, request);
}

void expect_matches_golden(Shading shading, const std::string& name) {
  const Scene scene = load_scene("cornell");
  RenderRequest request = request_from_scene(scene);
  request.shading = shading;
  const Image rendered = render_cpu_raster(scene, request).image();
  const Image golden = load_image(std::string(PIPEDIFF_IMAGES_DIR) + "/" + name);
  ASSERT_EQ(rendered.width, golden.width);
  ASSERT_EQ(rendered.height, golden.height);
  std::size_t differing = 0;
  for (std::size_t i = 0; i < golden.pixels.size(); ++i)
    differing += !(golden.pixels[i] == rendered.pixels[i]);
  if (differing) {
    const std::string actual = ::testing::TempDir() + "actual-" + name;
    save_png(actual, rendered);
    ADD_FAILURE() << differing << " pixels differ from images/" << name << "; the render is in "
                  << actual;
  }
}

}  // namespace

TEST(Golden, CornellFlat) { expect_matches_golden(Shading::flat, "cornell-flat.png"); }
TEST(Golden, CornellGouraud) { expect_matches_golden(Shading::gouraud, "cornell-gouraud.png"); }
TEST(Golden, CornellPhong) { expect_matches_golden(Shading::phong, "cornell-phong.png"); }
