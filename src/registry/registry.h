// The pipelines of this build by the names the README gives them, with what each can do, and the
// one place that makes their renderers. The CLI, the tests, the window and the benchmarks create
// renderers here; nothing else in src/ sees reference/ or gl/.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "pipeline/capabilities.h"
#include "pipeline/renderer.h"

namespace pipediff {

// How a renderer is made, as opposed to what it is asked to draw (RenderRequest).
struct RendererOptions {
  std::string context = "egl";  // GL pipelines: egl or osmesa (checked for every pipeline)
  // Threads a renderer draws on: 0 for the machine's cores. cpu-raster and cpu-ray take it as it
  // is; for GL pipelines it becomes llvmpipe's LP_NUM_THREADS, which the first GL context of the
  // process fixes (0 leaves LP_NUM_THREADS as the environment has it: llvmpipe's own default is
  // the machine's cores too).
  int threads = 0;
  // The caller draws one frame and goes (render, diff): nothing is kept between frames for the
  // next one's speed (cpu-raster's primitives: 300 MB for a million triangles).
  bool one_frame = false;
};

// The threads `options` asks for: its count, or the machine's cores for 0.
int renderer_threads(const RendererOptions& options);

// Every pipeline's capabilities, in the README's order.
const std::vector<const PipelineCapabilities*>& pipelines();

// Throws InputError listing the available pipelines when `name` is not one of them.
const PipelineCapabilities& find_pipeline(std::string_view name);

// Throws InputError for an unknown pipeline or context. A GL renderer takes its context (shared
// with other renderers of the same profile and platform) here, so a missing driver fails here.
std::unique_ptr<Renderer> create_renderer(std::string_view name,
                                          const RendererOptions& options = {});

// Throws InputError naming the option when a context is not egl or osmesa, or threads is
// negative or above 256.
void check_renderer_options(const RendererOptions& options);

}  // namespace pipediff
