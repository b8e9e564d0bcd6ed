// An OpenGL 3.3 core context with no window and no surface: EGL's Mesa surfaceless platform
// (llvmpipe, or softpipe as GALLIUM_DRIVER says), else the first EGL device. It draws into a
// framebuffer object only.
#pragma once

#include <EGL/egl.h>

namespace gl33 {

class EglContext {
 public:
  EglContext();  // made current; throws Failure saying what EGL refused
  ~EglContext();
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

 private:
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
};

}  // namespace gl33
