// Renderer: one pipeline as an object that persists. load(scene) builds what the scene's geometry
// needs (GL buffers and textures, a BVH) once; render(request) draws it, as often as asked, with
// the scene's current camera, lights and settings, keeping what it built (a GL context, compiled
// programs, a framebuffer of the last size). The one-shot CLI, the tests, the window and the
// benchmarks all draw through this interface (registry/registry.h makes the renderers).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include "pipeline/capabilities.h"
#include "pipeline/frame.h"
#include "pipeline/pixel_trace.h"
#include "pipeline/render_request.h"
#include "scene/scene.h"

namespace pipediff {

// How often each kind of set-up has run in a renderer's life: what "set-up once" means, counted.
struct SetupCounts {
  int scene_loads = 0;      // load() calls
  int contexts = 0;         // GL contexts taken (created, or shared with another renderer)
  int programs = 0;         // GLSL programs compiled and linked
  int geometry_builds = 0;  // vertex lists built and uploaded, or BVHs built
  int texture_uploads = 0;  // textures uploaded
  int framebuffers = 0;     // framebuffers allocated
  int frames = 0;           // render() calls that drew

  friend bool operator==(const SetupCounts&, const SetupCounts&) = default;
};

// What a long render is doing, for a progress line: a step ("tracing") and how far it has got,
// 0 to 1, or negative when it cannot tell. Called from any of the renderer's threads.
using RenderProgress = std::function<void(std::string_view step, double fraction)>;

class Renderer {
 public:
  virtual ~Renderer() = default;
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  const PipelineCapabilities& capabilities() const { return capabilities_; }
  std::string_view name() const { return capabilities_.pipeline; }

  // Takes the scene. The renderer keeps a reference: the scene must outlive it (or the next
  // load). Its meshes, instances, materials and textures are read here and must not change
  // until the next load; its camera, lights and settings are read at every render and may.
  void load(const Scene& scene);

  // Draws the loaded scene. Throws InputError when the request asks for what the pipeline
  // cannot do (capabilities.h: refusals) or when the scene cannot be drawn (a GL error).
  Frame render(const RenderRequest& request);

  // How pixel (x, y), rows from the top, of render(request) got its colour (pixel_trace.h), as
  // the scene stands now; draws no frame and changes nothing a later render draws. The request
  // is checked as render checks it. std::nullopt where the pipeline cannot trace (only
  // cpu-raster can); throws std::out_of_range for a pixel outside the request's image.
  std::optional<PixelTrace> trace_pixel(const RenderRequest& request, int x, int y);

  // From now until it is set again (to {} for none), `progress` hears what each render is doing,
  // where a pipeline can tell (cpu-ray: building its BVH, tracing its rays).
  void set_progress(RenderProgress progress) { progress_ = std::move(progress); }

  const SetupCounts& setup_counts() const { return counts_; }

  // What the last render built and how long it took, one line or empty, for `render --verbose`.
  const std::string& report() const { return report_; }

 protected:
  explicit Renderer(const PipelineCapabilities& capabilities) : capabilities_(capabilities) {}

  virtual void on_load(const Scene& scene) = 0;
  // The request has been checked against the capabilities.
  virtual Frame draw(const Scene& scene, const RenderRequest& request) = 0;
  // The request has been checked and (x, y) lies inside its image. By default: cannot trace.
  virtual std::optional<PixelTrace> on_trace(const Scene& scene, const RenderRequest& request,
                                             int x, int y);

  // Tells the progress listener, if there is one.
  void report_progress(std::string_view step, double fraction) const {
    if (progress_) progress_(step, fraction);
  }

  SetupCounts counts_;
  std::string report_;

 private:
  const PipelineCapabilities& capabilities_;
  const Scene* scene_ = nullptr;
  RenderProgress progress_;
};

}  // namespace pipediff
