// GlContext: an offscreen OpenGL context with its own function table. Platforms: `egl`
// (EGL_EXT_platform_device on a GPU, else Mesa's surfaceless platform) and `osmesa` (libOSMesa,
// loaded at run time because Mesa 25.1 removed it). Renderers share one context per platform
// and profile (shared_gl_context) and make it current before each use: another renderer's
// context may be current in between.
#pragma once

#include <memory>
#include <string>
#include <string_view>

#include "pipeline/frame.h"
#include "platform/gl_functions.h"

namespace pipediff {

enum class GlProfile {
  core_33,           // OpenGL 3.3 core: gl-shader
  compatibility_21,  // OpenGL 2.1 compatibility: gl-fixed
};

class GlContext {
 public:
  virtual ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  // Makes this the current context (nothing when pipediff made it current last). The platform's
  // own record cannot say: libOSMesa and Mesa's EGL driver share libglapi's current context,
  // so making an OSMesa context current leaves eglGetCurrentContext naming the EGL one.
  void make_current() const;

  const GlFunctions& gl() const { return gl_; }
  // The platform and GL's vendor, renderer and version strings, for reports.
  const DeviceInfo& device() const { return device_; }

 protected:
  GlContext() = default;
  // The platform's make-current call.
  virtual void activate() const = 0;
  // Loads the function table and reads the strings; call once the context is current.
  void finish_setup(GlFunctions::ProcLoader get_proc, void* user, std::string platform);

  GlFunctions gl_;
  DeviceInfo device_;
};

// A new context, current on return. `platform` is "egl" or "osmesa". Throws InputError naming
// what failed and what to try.
std::unique_ptr<GlContext> create_gl_context(std::string_view platform, GlProfile profile);

// The process's one context of this platform and profile while anything holds it (created on
// first use), current on return.
std::shared_ptr<GlContext> shared_gl_context(std::string_view platform, GlProfile profile);

std::unique_ptr<GlContext> create_egl_context(GlProfile profile);
std::unique_ptr<GlContext> create_osmesa_context(GlProfile profile);

}  // namespace pipediff
