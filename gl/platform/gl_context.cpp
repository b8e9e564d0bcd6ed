// The platform-independent half of GlContext.
#include "platform/gl_context.h"

#include "base/error.h"

namespace pipediff {

void GlContext::finish_setup(GlFunctions::ProcLoader get_proc, void* user, std::string platform) {
  gl_.load(get_proc, user);
  if (!gl_.GetString || !gl_.GetError) {
    throw InputError(platform, 0, "the context gave no glGetString; the GL driver is unusable");
  }
  const auto text = [&](GLenum name) {
    const auto* s = reinterpret_cast<const char*>(gl_.GetString(name));
    return std::string(s ? s : "?");
  };
  info_ = {std::move(platform), text(GL_VENDOR), text(GL_RENDERER), text(GL_VERSION)};
}

std::unique_ptr<GlContext> create_gl_context(std::string_view platform, GlProfile profile) {
  if (platform == "egl") return create_egl_context(profile);
  if (platform == "osmesa") return create_osmesa_context(profile);
  throw InputError("--context: unknown context '" + std::string(platform) + "'; use egl or osmesa");
}

}  // namespace pipediff
