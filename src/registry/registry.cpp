// The table of pipelines, by the names the README gives them.
#include "registry/registry.h"

#include <algorithm>
#include <cstdlib>
#include <string>
#include <thread>

#include "base/error.h"
#include "fixed/gl_fixed.h"
#include "raster/cpu_raster.h"
#include "raytrace/cpu_ray.h"
#include "shader/gl_shader.h"

namespace pipediff {
namespace {

struct Entry {
  const PipelineCapabilities& capabilities;
  std::unique_ptr<Renderer> (*create)(const RendererOptions& options);
};

// llvmpipe reads LP_NUM_THREADS when its screen is made, at the first context of a display: the
// same count as the CPU pipelines', so that a comparison of speeds is fair.
void hand_threads_to_llvmpipe(const RendererOptions& options) {
  if (options.threads > 0) setenv("LP_NUM_THREADS", std::to_string(options.threads).c_str(), 1);
}

const std::vector<Entry>& entries() {
  static const std::vector<Entry> table = {
      {cpu_raster_capabilities(),
       [](const RendererOptions& o) {
         return make_cpu_raster_renderer(renderer_threads(o), !o.one_frame);
       }},
      {cpu_ray_capabilities(),
       [](const RendererOptions& o) { return make_cpu_ray_renderer(renderer_threads(o)); }},
      {gl_shader_capabilities(),
       [](const RendererOptions& o) {
         hand_threads_to_llvmpipe(o);
         return make_gl_shader_renderer(o.context);
       }},
      {gl_fixed_capabilities(),
       [](const RendererOptions& o) {
         hand_threads_to_llvmpipe(o);
         return make_gl_fixed_renderer(o.context);
       }},
  };
  return table;
}

}  // namespace

const std::vector<const PipelineCapabilities*>& pipelines() {
  static const std::vector<const PipelineCapabilities*> list = [] {
    std::vector<const PipelineCapabilities*> out;
    for (const Entry& entry : entries()) out.push_back(&entry.capabilities);
    return out;
  }();
  return list;
}

const PipelineCapabilities& find_pipeline(std::string_view name) {
  std::string names;
  for (const PipelineCapabilities* p : pipelines()) {
    if (p->pipeline == name) return *p;
    names += (names.empty() ? "" : ", ") + std::string(p->pipeline);
  }
  throw InputError("unknown pipeline '" + std::string(name) + "'; this build has " + names);
}

int renderer_threads(const RendererOptions& options) {
  return options.threads > 0 ? options.threads
                             : int(std::max(1u, std::thread::hardware_concurrency()));
}

void check_renderer_options(const RendererOptions& options) {
  if (options.context != "egl" && options.context != "osmesa") {
    throw InputError("--context: unknown context '" + options.context + "'; use egl or osmesa");
  }
  if (options.threads < 0 || options.threads > 256) {
    throw InputError("--threads: " + std::to_string(options.threads) +
                     " is not a thread count; use 1 to 256, or 0 for the machine's cores");
  }
}

std::unique_ptr<Renderer> create_renderer(std::string_view name, const RendererOptions& options) {
  const PipelineCapabilities& wanted = find_pipeline(name);
  check_renderer_options(options);
  for (const Entry& entry : entries()) {
    if (&entry.capabilities == &wanted) return entry.create(options);
  }
  throw InputError("unknown pipeline '" + std::string(name) + "'");
}

}  // namespace pipediff
