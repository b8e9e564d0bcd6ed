// Uploading the scene's textures once, filtered as the texture rule asks at each bind.
#include "scene_textures.h"

#include <vector>

namespace pipediff {

void SceneTextures::clear() {
  for (auto& [index, texture] : textures_) gl_.DeleteTextures(1, &texture);
  textures_.clear();
}

void SceneTextures::bind(const Scene& scene, int index, TextureFilter filter, bool clamp_to_edge) {
  auto [it, added] = textures_.try_emplace(index, 0);
  if (added) {
    gl_.GenTextures(1, &it->second);
    gl_.BindTexture(GL_TEXTURE_2D, it->second);
    // GL's first row is t = 0, the image's bottom: uploaded bottom row first, t is v itself,
    // with no 1 - v in any pipeline's arithmetic to round differently.
    const Image& image = scene.textures[index].image;
    std::vector<Rgba8> bottom_first;
    bottom_first.reserve(image.pixels.size());
    for (int y = image.height - 1; y >= 0; --y)
      bottom_first.insert(bottom_first.end(), &image.at(0, y), &image.at(0, y) + image.width);
    gl_.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    gl_.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, image.width, image.height, 0, GL_RGBA,
                   GL_UNSIGNED_BYTE, bottom_first.data());
    ++uploads_;
  } else {
    gl_.BindTexture(GL_TEXTURE_2D, it->second);
  }
  // Wrapping is the material's (an MTL's -clamp), filtering the rule's: set at every bind.
  const GLint wrap = clamp_to_edge ? GL_CLAMP_TO_EDGE : GL_REPEAT;
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap);
  const GLint mode = filter == TextureFilter::gl_bilinear ? GL_LINEAR : GL_NEAREST;
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, mode);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, mode);
  check_gl(gl_, "glTexImage2D");
}

}  // namespace pipediff
