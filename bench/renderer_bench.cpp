// Frame cost of each pipeline through the renderer interface, warm and one-shot, side by side in
// one run: `warm` renders frame after frame through one persistent renderer (the window's and
// the suite's case: set-up paid once), `one_shot` makes, loads and renders a fresh renderer per
// frame (the CLI's case, and what every GL render cost before renderers persisted: context,
// program compile, geometry upload, framebuffer). Every frame is read back whole (colour, depth,
// ids). Scene: the Cornell box at 512x512, its own Phong shading (Gouraud for gl-fixed), the gl
// preset fitted to each pipeline. Medians of 9 repetitions, wall-clock time (llvmpipe draws on
// its own threads).
//
// Usage: pipediff_renderer_bench [Google Benchmark flags], e.g. --benchmark_filter=gl-shader
#include <benchmark/benchmark.h>

#include "base/warnings.h"
#include "registry/registry.h"
#include "scene/scene_file.h"

namespace pipediff {
namespace {

const Scene& cornell() {
  static const Scene scene = load_scene("cornell");
  return scene;
}

RenderRequest request_for(const std::string& pipeline) {
  const PipelineCapabilities& capabilities = find_pipeline(pipeline);
  RenderRequest request = request_from_scene(cornell());
  if (!capabilities.can_shade(request.shading)) request.shading = Shading::gouraud;
  request.rules = fit_rules("gl", capabilities).rules;
  return request;
}

void warm(benchmark::State& state, const std::string& pipeline) {
  const RenderRequest request = request_for(pipeline);
  const auto renderer = create_renderer(pipeline);
  renderer->load(cornell());
  renderer->render(request);  // the set-up, before the clock
  for (auto _ : state) benchmark::DoNotOptimize(renderer->render(request));
}

void one_shot(benchmark::State& state, const std::string& pipeline) {
  const RenderRequest request = request_for(pipeline);
  for (auto _ : state) {
    const auto renderer = create_renderer(pipeline);
    renderer->load(cornell());
    benchmark::DoNotOptimize(renderer->render(request));
  }
}

const bool registered = [] {
  for (const PipelineCapabilities* pipeline : pipelines()) {
    const std::string name(pipeline->pipeline);
    for (auto [kind, function] : {std::pair{"warm", &warm}, std::pair{"one_shot", &one_shot}}) {
      benchmark::RegisterBenchmark(("cornell_512/" + name + "/" + kind).c_str(), function, name)
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime()
          ->MinTime(0.3)
          ->Repetitions(9)
          ->ReportAggregatesOnly(true);
    }
  }
  return true;
}();

}  // namespace
}  // namespace pipediff

BENCHMARK_MAIN();
