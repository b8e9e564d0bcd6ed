// One frame of a pipeline by name, for the tests of the pipelines together: a fresh renderer
// (made, loaded, rendered, as the one-shot CLI draws), the request's rules fitted to the
// pipeline as the CLI's presets fit them.
#pragma once

#include "pipeline/renderer.h"
#include "registry/registry.h"
#include "render_once.h"

namespace pipediff::test {

inline Frame render_with(const char* pipeline, const Scene& scene, const RenderRequest& request,
                         const char* context = "egl") {
  return render_once(create_renderer(pipeline, {context}), scene,
                     fitted(request, find_pipeline(pipeline)));
}

}  // namespace pipediff::test
