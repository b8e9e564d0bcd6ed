// What the tests share to draw a frame: through the renderer interface, one fresh renderer a
// frame (made, loaded, rendered), as the one-shot CLI draws; and a request fitted to a pipeline
// as the CLI's presets fit it.
#pragma once

#include <memory>

#include "pipeline/capabilities.h"
#include "pipeline/renderer.h"

namespace pipediff::test {

inline Frame render_once(std::unique_ptr<Renderer> renderer, const Scene& scene,
                         const RenderRequest& request) {
  renderer->load(scene);
  return renderer->render(request);
}

// Every rule the pipeline cannot follow held at the pipeline's own value.
inline RenderRequest fitted(RenderRequest request, const PipelineCapabilities& pipeline) {
  request.rules = fit_rules(RuleSpec{request.rules, {}}, pipeline).rules;
  return request;
}

}  // namespace pipediff::test
