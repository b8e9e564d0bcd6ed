// Uploading the scene's textures with the filter the texture rule asks for.
#include "scene_textures.h"

namespace pipediff {

SceneTextures::~SceneTextures() {
  for (auto& [index, texture] : textures_) gl_.DeleteTextures(1, &texture);
}

void SceneTextures::bind(int index) {
  auto [it, added] = textures_.try_emplace(index, 0);
  if (!added) {
    gl_.BindTexture(GL_TEXTURE_2D, it->second);
    return;
  }
  gl_.GenTextures(1, &it->second);
  gl_.BindTexture(GL_TEXTURE_2D, it->second);
  const Image& image = scene_.textures[index].image;
  gl_.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl_.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, image.width, image.height, 0, GL_RGBA,
                 GL_UNSIGNED_BYTE, image.pixels.data());
  const GLint mode = filter_ == TextureFilter::gl_bilinear ? GL_LINEAR : GL_NEAREST;
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, mode);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, mode);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  check_gl(gl_, "glTexImage2D");
}

}  // namespace pipediff
