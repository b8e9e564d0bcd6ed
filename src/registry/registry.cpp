// The table of pipelines, by the names of DESIGN.md.
#include "registry/registry.h"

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

const std::vector<Entry>& entries() {
  static const std::vector<Entry> table = {
      {cpu_raster_capabilities(),
       [](const RendererOptions&) { return make_cpu_raster_renderer(); }},
      {cpu_ray_capabilities(), [](const RendererOptions&) { return make_cpu_ray_renderer(); }},
      {gl_shader_capabilities(),
       [](const RendererOptions& o) { return make_gl_shader_renderer(o.context); }},
      {gl_fixed_capabilities(),
       [](const RendererOptions& o) { return make_gl_fixed_renderer(o.context); }},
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

void check_renderer_options(const RendererOptions& options) {
  if (options.context != "egl" && options.context != "osmesa") {
    throw InputError("--context: unknown context '" + options.context + "'; use egl or osmesa");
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
