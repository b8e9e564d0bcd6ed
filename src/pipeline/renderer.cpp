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

std::optional<PixelTrace> Renderer::trace_pixel(const RenderRequest& request, int x, int y) {
  if (!scene_) throw std::logic_error(std::string(name()) + ": trace before load");
  check_request(capabilities_, request);
  if (x < 0 || y < 0 || x >= request.width || y >= request.height) {
    throw std::out_of_range(std::string(name()) + ": pixel (" + std::to_string(x) + ", " +
                            std::to_string(y) + ") is outside the " +
                            std::to_string(request.width) + "x" + std::to_string(request.height) +
                            " image");
  }
  return on_trace(*scene_, request, x, y);
}

std::optional<PixelTrace> Renderer::on_trace(const Scene&, const RenderRequest&, int, int) {
  return std::nullopt;
}

}  // namespace pipediff
