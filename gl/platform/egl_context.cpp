// The egl platform: a GPU through EGL_EXT_platform_device where a driver offers one, else
// Mesa's EGL_MESA_platform_surfaceless (llvmpipe or softpipe, as GALLIUM_DRIVER says). The
// context has no surface: renderers draw into framebuffer objects.
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdio>
#include <cstring>
#include <memory>
#include <string>

#include "base/error.h"
#include "platform/gl_context.h"

namespace pipediff {
namespace {

bool has_extension(const char* list, const char* name) {
  if (!list) return false;
  const std::size_t length = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)); p += length) {
    if ((p == list || p[-1] == ' ') && (p[length] == ' ' || p[length] == '\0')) return true;
  }
  return false;
}

std::string egl_error() {
  char code[16];
  std::snprintf(code, sizeof code, "0x%04X", unsigned(eglGetError()));
  return code;
}

[[noreturn]] void fail(const std::string& what) {
  throw InputError("EGL", 0, what + "; try --context osmesa, or GALLIUM_DRIVER=llvmpipe");
}

void* egl_proc(const char* name, void*) { return reinterpret_cast<void*>(eglGetProcAddress(name)); }

// The EGL display: initialised on first use and kept for the life of the process, never
// terminated. eglTerminate would take every other renderer's contexts with it; initialising
// again costs more than a frame; and Mesa unloads its driver there, after which what the
// driver's globals held is reported by LeakSanitizer as leaked.
class EglDisplay {
 public:
  static std::shared_ptr<EglDisplay> shared() {
    static std::shared_ptr<EglDisplay> display;
    if (!display) display = std::shared_ptr<EglDisplay>(new EglDisplay());
    return display;
  }
  EglDisplay(const EglDisplay&) = delete;
  EglDisplay& operator=(const EglDisplay&) = delete;

  EGLDisplay handle() const { return display_; }
  const std::string& platform() const { return platform_; }

 private:
  EglDisplay() {
    const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (!get_platform_display) fail("this EGL has no eglGetPlatformDisplayEXT");

    platform_ = "egl surfaceless";
    display_ = gpu_display(client, get_platform_display);
    if (display_ != EGL_NO_DISPLAY) {
      platform_ = "egl device";
    } else if (has_extension(client, "EGL_MESA_platform_surfaceless")) {
      display_ = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    }
    if (display_ == EGL_NO_DISPLAY) fail("no EGL device or surfaceless platform is available");
    if (!eglInitialize(display_, nullptr, nullptr)) {
      fail("eglInitialize failed (EGL error " + egl_error() + ")");
    }
  }

  // The first EGL device that is not Mesa's software device, when the driver lists devices.
  static EGLDisplay gpu_display(const char* client, PFNEGLGETPLATFORMDISPLAYEXTPROC get_display) {
    if (!has_extension(client, "EGL_EXT_platform_device")) return EGL_NO_DISPLAY;
    auto query_devices =
        reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
    auto device_string = reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(
        eglGetProcAddress("eglQueryDeviceStringEXT"));
    if (!query_devices || !device_string) return EGL_NO_DISPLAY;
    EGLDeviceEXT devices[16];
    EGLint count = 0;
    if (!query_devices(16, devices, &count)) return EGL_NO_DISPLAY;
    for (EGLint i = 0; i < count; ++i) {
      if (has_extension(device_string(devices[i], EGL_EXTENSIONS), "EGL_MESA_device_software")) {
        continue;
      }
      const EGLDisplay display = get_display(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
      if (display != EGL_NO_DISPLAY) return display;
    }
    return EGL_NO_DISPLAY;
  }

  EGLDisplay display_ = EGL_NO_DISPLAY;
  std::string platform_;
};

class EglContext final : public GlContext {
 public:
  explicit EglContext(GlProfile profile) : display_(EglDisplay::shared()) {
    const EGLDisplay display = display_->handle();
    if (!eglBindAPI(EGL_OPENGL_API)) fail("this EGL cannot bind desktop OpenGL");

    const bool core = profile == GlProfile::core_33;
    const EGLint attributes[] = {
        EGL_CONTEXT_MAJOR_VERSION,
        core ? 3 : 2,
        EGL_CONTEXT_MINOR_VERSION,
        core ? 3 : 1,
        EGL_CONTEXT_OPENGL_PROFILE_MASK,
        core ? EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT : EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT,
        EGL_NONE};
    EGLConfig config = EGL_NO_CONFIG_KHR;
    if (!has_extension(eglQueryString(display, EGL_EXTENSIONS), "EGL_KHR_no_config_context")) {
      const EGLint wanted[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
      EGLint count = 0;
      if (!eglChooseConfig(display, wanted, &config, 1, &count) || count == 0) {
        fail("no EGL config renders desktop OpenGL");
      }
    }
    context_ = eglCreateContext(display, config, EGL_NO_CONTEXT, attributes);
    if (context_ == EGL_NO_CONTEXT) {
      fail(std::string("cannot create an OpenGL ") + (core ? "3.3 core" : "2.1 compatibility") +
           " context (EGL error " + egl_error() + ")");
    }
    make_current();
    finish_setup(egl_proc, nullptr, display_->platform());
  }

  ~EglContext() override {
    if (context_ == EGL_NO_CONTEXT) return;
    if (eglGetCurrentContext() == context_) {
      eglMakeCurrent(display_->handle(), EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    }
    eglDestroyContext(display_->handle(), context_);
  }

  void activate() const override {
    // EGL may still name this context current after an OSMesa context took libglapi's current
    // context; then eglMakeCurrent would do nothing. Let go of it first.
    if (eglGetCurrentContext() == context_) {
      eglMakeCurrent(display_->handle(), EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    }
    if (!eglMakeCurrent(display_->handle(), EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) {
      fail("eglMakeCurrent without a surface failed (EGL error " + egl_error() + ")");
    }
  }

 private:
  std::shared_ptr<EglDisplay> display_;
  EGLContext context_ = EGL_NO_CONTEXT;
};

}  // namespace

std::unique_ptr<GlContext> create_egl_context(GlProfile profile) {
  return std::make_unique<EglContext>(profile);
}

}  // namespace pipediff
