// The platform-independent half of GlContext, and the shared contexts.
#include "platform/gl_context.h"

#include <map>
#include <utility>

#include "base/error.h"

namespace pipediff {
namespace {

const GlContext* current_context = nullptr;  // the one pipediff made current last

}  // namespace

GlContext::~GlContext() {
  if (current_context == this) current_context = nullptr;
}

void GlContext::make_current() const {
  if (current_context == this) return;
  activate();
  current_context = this;
}

void GlContext::finish_setup(GlFunctions::ProcLoader get_proc, void* user, std::string platform) {
  gl_.load(get_proc, user);
  if (!gl_.GetString || !gl_.GetError) {
    throw InputError(platform, 0, "the context gave no glGetString; the GL driver is unusable");
  }
  const auto text = [&](GLenum name) {
    const auto* s = reinterpret_cast<const char*>(gl_.GetString(name));
    return std::string(s ? s : "?");
  };
  device_ = {std::move(platform), text(GL_VENDOR), text(GL_RENDERER), text(GL_VERSION)};
}

std::unique_ptr<GlContext> create_gl_context(std::string_view platform, GlProfile profile) {
  if (platform == "egl") return create_egl_context(profile);
  if (platform == "osmesa") return create_osmesa_context(profile);
  throw InputError("--context: unknown context '" + std::string(platform) + "'; use egl or osmesa");
}

std::shared_ptr<GlContext> shared_gl_context(std::string_view platform, GlProfile profile) {
  // Weak, so that the last renderer to let go of a context destroys it.
  static std::map<std::pair<std::string, GlProfile>, std::weak_ptr<GlContext>> contexts;
  std::weak_ptr<GlContext>& slot = contexts[{std::string(platform), profile}];
  std::shared_ptr<GlContext> context = slot.lock();
  if (!context) {
    context = create_gl_context(platform, profile);
    slot = context;
  }
  context->make_current();
  return context;
}

}  // namespace pipediff
