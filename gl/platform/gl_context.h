// GlContext: an offscreen OpenGL context, current from creation to destruction, with its own
// function table. Platforms: `egl` (EGL_EXT_platform_device on a GPU, else Mesa's surfaceless
// platform) and `osmesa` (libOSMesa, loaded at run time because Mesa 25.1 removed it).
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

// What the context runs on, for reports and `render --verbose`.
struct GlInfo {
  std::string platform;  // "egl surfaceless", "egl device", "osmesa"
  std::string vendor, renderer, version;
};

class GlContext {
 public:
  virtual ~GlContext() = default;
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  const GlFunctions& gl() const { return gl_; }
  const GlInfo& info() const { return info_; }
  DeviceInfo device() const {
    return {info_.platform, info_.vendor, info_.renderer, info_.version};
  }

 protected:
  GlContext() = default;
  // Loads the function table and reads the strings; call once the context is current.
  void finish_setup(GlFunctions::ProcLoader get_proc, void* user, std::string platform);

  GlFunctions gl_;
  GlInfo info_;
};

// `platform` is "egl" or "osmesa". Throws InputError naming what failed and what to try.
std::unique_ptr<GlContext> create_gl_context(std::string_view platform, GlProfile profile);

std::unique_ptr<GlContext> create_egl_context(GlProfile profile);
std::unique_ptr<GlContext> create_osmesa_context(GlProfile profile);

}  // namespace pipediff
