// Uploading the scene's textures once, filtered as the texture rule asks at each bind.
#include "scene_textures.h"

namespace pipediff {

void SceneTextures::clear() {
  for (auto& [index, texture] : textures_) gl_.DeleteTextures(1, &texture);
  textures_.clear();
}

void SceneTextures::bind(const Scene& scene, int index, TextureFilter filter) {
  auto [it, added] = textures_.try_emplace(index, 0);
  if (added) {
    gl_.GenTextures(1, &it->second);
    gl_.BindTexture(GL_TEXTURE_2D, it->second);
    const Image& image = scene.textures[index].image;
    gl_.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    gl_.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, image.width, image.height, 0, GL_RGBA,
                   GL_UNSIGNED_BYTE, image.pixels.data());
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    ++uploads_;
  } else {
    gl_.BindTexture(GL_TEXTURE_2D, it->second);
  }
  const GLint mode = filter == TextureFilter::gl_bilinear ? GL_LINEAR : GL_NEAREST;
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, mode);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, mode);
  check_gl(gl_, "glTexImage2D");
}

}  // namespace pipediff
