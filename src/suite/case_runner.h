// Drawing and judging one suite case, inside a worker process: the renderers and the last scene
// stay loaded from case to case (a pipeline's context, programs and buffers are made once per
// worker), golden images are read, outside renderers are run as commands.
#pragma once

#include <map>
#include <memory>
#include <string>

#include "pipeline/renderer.h"
#include "scene/scene.h"
#include "suite/manifest.h"
#include "suite/suite_result.h"

namespace pipediff {

class CaseRunner {
 public:
  // `manifest_folder`: where commands run and relative paths start; `out`: the run's folder,
  // where cases that do not pass write their diff folder (cases/NAME) and commands their files.
  // Its renderers draw on `threads` threads.
  CaseRunner(std::string manifest_folder, std::string out, int threads);
  ~CaseRunner();

  // Never throws for a problem of the case itself: that is its outcome.
  CaseResult run(const SuiteCase& c);

 private:
  struct Side;
  Side draw_side(const SuiteCase& c, const SuiteSide& side, const std::string& pipeline,
                 const std::string& rules, const std::string& letter);
  Renderer& renderer_for(const std::string& pipeline, const std::string& context);
  void use_scene(const SuiteCase& c);

  std::string manifest_folder_, out_, work_;
  int threads_;
  Scene scene_;
  std::string scene_key_;  // which case's scene scene_ holds
  int scene_generation_ = 0;
  struct Loaded {
    std::unique_ptr<Renderer> renderer;
    int generation = -1;  // the scene_generation_ it last loaded
  };
  std::map<std::string, Loaded> renderers_;  // by pipeline and context
};

// The id image an outside renderer may write: RGB = id in 24 bits (R the low byte), white for
// no primitive. Throws InputError for a size other than width x height.
std::vector<std::uint32_t> decode_id_image(const Image& ids, int width, int height,
                                           const std::string& path);

}  // namespace pipediff
