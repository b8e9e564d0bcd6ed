// Opening EGL without a window system and making a core context current without a surface.
#include "egl_context.h"

#include <cstdio>
#include <cstring>
#include <string>

#include <EGL/eglext.h>

#include "failure.h"

namespace gl33 {
namespace {

bool has(const char* extensions, const char* name) {
  if (!extensions) return false;
  const std::size_t length = std::strlen(name);
  for (const char* at = std::strstr(extensions, name); at; at = std::strstr(at + 1, name)) {
    if ((at == extensions || at[-1] == ' ') && (at[length] == ' ' || at[length] == '\0'))
      return true;
  }
  return false;
}

std::string egl_error() {
  char code[16];
  std::snprintf(code, sizeof code, "0x%04X", unsigned(eglGetError()));
  return code;
}

// Mesa's surfaceless platform first; else a device, for drivers that offer only that.
EGLDisplay open_display() {
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  const auto get_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!get_display) throw Failure("this EGL has no eglGetPlatformDisplayEXT");
  if (has(client, "EGL_MESA_platform_surfaceless")) {
    const EGLDisplay d = get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (d != EGL_NO_DISPLAY && eglInitialize(d, nullptr, nullptr)) return d;
  }
  const auto query_devices =
      reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
  if (has(client, "EGL_EXT_platform_device") && query_devices) {
    EGLDeviceEXT devices[8];
    EGLint count = 0;
    if (query_devices(8, devices, &count) && count > 0) {
      const EGLDisplay d = get_display(EGL_PLATFORM_DEVICE_EXT, devices[0], nullptr);
      if (d != EGL_NO_DISPLAY && eglInitialize(d, nullptr, nullptr)) return d;
    }
  }
  throw Failure("no EGL surfaceless platform or device could be initialised (EGL error " +
                egl_error() + ")");
}

}  // namespace

EglContext::EglContext() {
  display_ = open_display();
  if (!eglBindAPI(EGL_OPENGL_API)) throw Failure("this EGL cannot bind desktop OpenGL");
  const EGLint attributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                               3,
                               EGL_CONTEXT_MINOR_VERSION,
                               3,
                               EGL_CONTEXT_OPENGL_PROFILE_MASK,
                               EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                               EGL_NONE};
  // No config is needed where EGL_KHR_no_config_context is offered: nothing is displayed.
  EGLConfig config = EGL_NO_CONFIG_KHR;
  if (!has(eglQueryString(display_, EGL_EXTENSIONS), "EGL_KHR_no_config_context")) {
    const EGLint wanted[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLint count = 0;
    if (!eglChooseConfig(display_, wanted, &config, 1, &count) || count == 0)
      throw Failure("EGL offers no configuration for desktop OpenGL");
  }
  context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, attributes);
  if (context_ == EGL_NO_CONTEXT)
    throw Failure("cannot create an OpenGL 3.3 core context (EGL error " + egl_error() + ")");
  if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
    throw Failure("cannot make the context current without a surface (EGL error " + egl_error() +
                  ")");
}

// The display is not terminated: Mesa unloads its driver there, and LeakSanitizer then counts
// what the driver's globals held as leaked. The process ends next anyway.
EglContext::~EglContext() {
  if (context_ == EGL_NO_CONTEXT) return;
  eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(display_, context_);
}

}  // namespace gl33
