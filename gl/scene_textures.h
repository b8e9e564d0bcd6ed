// SceneTextures: the scene's textures in GL, uploaded on first use and released together.
// Rows go up top first, so the texture coordinate t is 1 - v; they repeat, as the CPU side's do.
#pragma once

#include <map>

#include "pipeline/rules.h"
#include "platform/gl_functions.h"
#include "scene/scene.h"

namespace pipediff {

class SceneTextures {
 public:
  SceneTextures(const GlFunctions& gl, const Scene& scene, TextureFilter filter)
      : gl_(gl), scene_(scene), filter_(filter) {}
  ~SceneTextures();
  SceneTextures(const SceneTextures&) = delete;
  SceneTextures& operator=(const SceneTextures&) = delete;

  // Binds scene texture `index` to GL_TEXTURE_2D of the active unit.
  void bind(int index);

 private:
  const GlFunctions& gl_;
  const Scene& scene_;
  TextureFilter filter_;
  std::map<int, GLuint> textures_;
};

}  // namespace pipediff
