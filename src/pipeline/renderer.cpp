// The part of every renderer that is the same: the scene it holds and the check of a request.
#include "pipeline/renderer.h"

#include <stdexcept>

namespace pipediff {

void Renderer::load(const Scene& scene) {
  scene_ = &scene;
  ++counts_.scene_loads;
  on_load(scene);
}

Frame Renderer::render(const RenderRequest& request) {
  if (!scene_) throw std::logic_error(std::string(name()) + ": render before load");
  check_request(capabilities_, request);
  report_.clear();
  Frame frame = draw(*scene_, request);
  ++counts_.frames;
  return frame;
}

}  // namespace pipediff
