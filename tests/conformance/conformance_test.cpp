// Conformance: cpu-raster with the `gl` rules against the GL pipelines with the `gl` rules on
// Mesa's llvmpipe, scene by scene and shading by shading. Each case prints its figures. The
// target (issue 5): no coverage difference, no channel off by more than one step, at most
// 0.1% of pixels differing. Cases not there yet hold a measured bound and say why, so that
// they fail on any regression. The figures belong to one Mesa version: a different one fails
// loudly, naming itself, so the bounds get looked at again rather than drift.
#include <gtest/gtest.h>

#include <cctype>
#include <cstdio>

#include "compare/compare.h"
#include "expected_mesa.h"
#include "registry/registry.h"
#include "render_once.h"
#include "scene/scene_file.h"

using namespace pipediff;

namespace {

using test::expected_mesa;

struct ConformanceCase {
  const char* scene;
  const char* pipeline;
  Shading shading;
  // The bounds this case holds today: the target, or a measured gap with its reason.
  int max_abs = 1;
  double max_fraction = 0.001;
  std::size_t max_visibility = 0;
  const char* gap = nullptr;
  std::size_t max_coverage = 0;
  bool wireframe = false;
};

// A test name from the case: cornell_gl_shader_phong, bunny_58k_gl_fixed_wireframe.
std::string case_name(const ConformanceCase& c) {
  const char* shading[] = {"flat", "gouraud", "phong"};
  std::string scene = c.scene;
  scene = scene.substr(scene.rfind('/') + 1);
  scene = scene.substr(0, scene.find(".obj"));
  std::string name =
      scene + "_" + c.pipeline + "_" + (c.wireframe ? "wireframe" : shading[int(c.shading)]);
  for (char& ch : name) ch = std::isalnum((unsigned char)ch) ? ch : '_';
  return name;
}

const ConformanceCase cases[] = {
    {"cornell", "gl-shader", Shading::flat},
    {"cornell", "gl-shader", Shading::gouraud},
    {"cornell", "gl-shader", Shading::phong},
    {"cornell", "gl-fixed", Shading::flat},
    {"cornell", "gl-fixed", Shading::gouraud},
    {"cornell-textured", "gl-shader", Shading::flat},
    {"cornell-textured", "gl-shader", Shading::gouraud},
    {"cornell-textured", "gl-shader", Shading::phong},
    {"cornell-textured", "gl-fixed", Shading::flat},
    {"cornell-textured", "gl-fixed", Shading::gouraud},
    {"sphere", "gl-shader", Shading::flat},
    {"sphere", "gl-shader", Shading::gouraud},
    {"sphere", "gl-shader", Shading::phong},
    {"sphere", "gl-fixed", Shading::flat},
    {"sphere", "gl-fixed", Shading::gouraud},
    // The Stanford bunny subdivided to 58,784 triangles (scripts/setup.sh makes it), framed.
    {PIPEDIFF_MODELS_DIR "/bunny-58k.obj", "gl-shader", Shading::flat},
    {PIPEDIFF_MODELS_DIR "/bunny-58k.obj", "gl-shader", Shading::gouraud},
    {PIPEDIFF_MODELS_DIR "/bunny-58k.obj", "gl-shader", Shading::phong},
    {PIPEDIFF_MODELS_DIR "/bunny-58k.obj", "gl-fixed", Shading::flat},
    {PIPEDIFF_MODELS_DIR "/bunny-58k.obj", "gl-fixed", Shading::gouraud},
    // Wireframe (glPolygonMode(GL_LINE)): the draw module's clipper and unfilled stage, then
    // llvmpipe's lines (gl_lines.h). The cornell box matches to the pixel.
    {"cornell", "gl-shader", Shading::flat, 1, 0.001, 0, nullptr, 0, true},
    {"cornell", "gl-fixed", Shading::flat, 1, 0.001, 0, nullptr, 0, true},
    {"sphere", "gl-shader", Shading::flat, 16, 0.001, 0,
     "lines: 1 pixel drawn by cpu-raster only, one row off: its line's end snaps to exactly half "
     "a 1/256 step (53975.5), which llvmpipe must see just below (not yet explained; an ulp of "
     "the vertex's window y would do it)",
     1, true},
    {"sphere", "gl-fixed", Shading::flat, 16, 0.001, 0,
     "lines: 1 pixel drawn by cpu-raster only, one row off: its line's end snaps to exactly half "
     "a 1/256 step (53975.5), which llvmpipe must see just below (not yet explained; an ulp of "
     "the vertex's window y would do it)",
     1, true},
};

// gtest names the case by case_name; this keeps it from printing the case's bytes as well.
void PrintTo(const ConformanceCase& c, std::ostream* out) { *out << case_name(c); }

}  // namespace

class Conformance : public ::testing::TestWithParam<ConformanceCase> {};

TEST_P(Conformance, CpuRasterWithGlRulesAgainstLlvmpipe) {
  const ConformanceCase& c = GetParam();
  const Scene scene = load_scene(c.scene);
  RenderRequest request = request_from_scene(scene);
  request.shading = c.shading;
  request.wireframe = c.wireframe;
  request.rules = fit_rules("gl", find_pipeline(c.pipeline)).rules;
  const Frame gl = test::render_once(create_renderer(c.pipeline), scene, request);
  request.rules = fit_rules("gl", find_pipeline("cpu-raster")).rules;
  const Frame cpu = test::render_once(create_renderer("cpu-raster"), scene, request);
  ASSERT_NE(gl.device.version.find(expected_mesa), std::string::npos)
      << "these figures were measured on " << expected_mesa << "; this is " << gl.device.version
      << " (" << gl.device.renderer << "): rerun the conformance cases and update their bounds";

  const CompareResult r = compare(cpu, gl, ComparePolicy{});
  const double fraction = double(r.pixels_differing) / double(r.width * r.height);
  std::printf(
      "%-34s max_abs %3d  differing %6zu (%.4f%%)  coverage %zu  visibility %zu  shading "
      "%zu%s%s\n",
      case_name(c).c_str(), r.max_abs_overall, r.pixels_differing, 100.0 * fraction,
      r.causes->coverage, r.causes->visibility, r.causes->shading, c.gap ? "  gap: " : "",
      c.gap ? c.gap : "");
  EXPECT_LE(r.causes->coverage, c.max_coverage);
  EXPECT_LE(r.causes->visibility, c.max_visibility);
  EXPECT_LE(r.max_abs_overall, c.max_abs);
  EXPECT_LE(fraction, c.max_fraction);
}

INSTANTIATE_TEST_SUITE_P(Scenes, Conformance, ::testing::ValuesIn(cases),
                         [](const ::testing::TestParamInfo<ConformanceCase>& info) {
                           return case_name(info.param);
                         });
