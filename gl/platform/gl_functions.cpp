// Resolving the GL function table and checking GL errors.
#include "platform/gl_functions.h"

#include "base/error.h"

namespace pipediff {

int GlFunctions::load(ProcLoader get_proc, void* user) {
  int found = 0;
#define PIPEDIFF_GL_LOAD(name)                                         \
  name = reinterpret_cast<decltype(name)>(get_proc("gl" #name, user)); \
  found += name != nullptr;
  PIPEDIFF_GL_FUNCTIONS(PIPEDIFF_GL_LOAD)
#undef PIPEDIFF_GL_LOAD
  return found;
}

namespace {

const char* gl_error_name(GLenum error) {
  switch (error) {
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    default: return "an unknown GL error";
  }
}

}  // namespace

void check_gl(const GlFunctions& gl, const char* call) {
  const GLenum error = gl.GetError();
  if (error == GL_NO_ERROR) return;
  while (gl.GetError() != GL_NO_ERROR) {
  }
  throw InputError("OpenGL", 0, std::string(call) + " failed with " + gl_error_name(error));
}

}  // namespace pipediff
