// SceneTextures: the scene's textures in GL, each uploaded on first use and kept until the
// scene changes. Rows go up top first, so the texture coordinate t is 1 - v; they repeat, as
// the CPU side's do. The filter is the texture rule's, set at each bind.
#pragma once

#include <map>

#include "pipeline/rules.h"
#include "platform/gl_functions.h"
#include "scene/scene.h"

namespace pipediff {

class SceneTextures {
 public:
  // `uploads` counts the textures uploaded.
  SceneTextures(const GlFunctions& gl, int& uploads) : gl_(gl), uploads_(uploads) {}
  ~SceneTextures() { clear(); }
  SceneTextures(const SceneTextures&) = delete;
  SceneTextures& operator=(const SceneTextures&) = delete;

  // Binds scene texture `index` to GL_TEXTURE_2D of the active unit, filtered as `filter` says.
  void bind(const Scene& scene, int index, TextureFilter filter, bool clamp_to_edge);
  // Releases every texture (the context must be current).
  void clear();

 private:
  const GlFunctions& gl_;
  int& uploads_;
  std::map<int, GLuint> textures_;
};

}  // namespace pipediff
