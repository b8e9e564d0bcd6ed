// GlFunctions: the GL entry points pipediff uses, resolved per context through the platform's
// getProcAddress (libOSMesa and libOpenGL export the same gl* names, so nothing links them).
// Each member has the type of the matching gl* prototype: gl.Clear(...) calls glClear.
#pragma once

#ifndef GL_GLEXT_PROTOTYPES    // set by CMake for every file of pipediff_gl
#define GL_GLEXT_PROTOTYPES 1  // prototypes for decltype only; nothing here links libGL
#endif
#include <GL/gl.h>
#include <GL/glext.h>

#include <string>

namespace pipediff {

// clang-format off
#define PIPEDIFF_GL_FUNCTIONS(X)                                                                \
  /* state, clearing, reading */                                                              \
  X(GetError) X(GetString) X(GetIntegerv) X(Viewport) X(Enable) X(Disable) X(Clear)           \
  X(ClearColor) X(ClearDepth) X(ClearBufferuiv) X(ClearBufferfv) X(DepthFunc) X(DepthMask) X(CullFace)         \
  X(FrontFace) X(PolygonMode) X(PixelStorei) X(ReadPixels) X(ReadBuffer) X(DrawBuffers)       \
  X(Finish) X(Hint) X(PointSize) X(GetFloatv)                                                \
  /* framebuffer objects */                                                                   \
  X(GenFramebuffers) X(BindFramebuffer) X(FramebufferRenderbuffer) X(CheckFramebufferStatus)  \
  X(DeleteFramebuffers) X(GenRenderbuffers) X(BindRenderbuffer) X(RenderbufferStorage)        \
  X(DeleteRenderbuffers) X(GetFramebufferAttachmentParameteriv)                               \
  /* buffers and vertex arrays */                                                             \
  X(GenBuffers) X(BindBuffer) X(BufferData) X(DeleteBuffers) X(GenVertexArrays)               \
  X(BindVertexArray) X(DeleteVertexArrays) X(VertexAttribPointer) X(VertexAttribIPointer)     \
  X(EnableVertexAttribArray) X(DrawArrays) X(GetBufferSubData) X(BindBufferBase)              \
  /* shaders */                                                                               \
  X(CreateShader) X(ShaderSource) X(CompileShader) X(GetShaderiv) X(GetShaderInfoLog)         \
  X(CreateProgram) X(AttachShader) X(LinkProgram) X(GetProgramiv) X(GetProgramInfoLog)        \
  X(UseProgram) X(DeleteShader) X(DeleteProgram) X(GetUniformLocation) X(Uniform1i)           \
  X(Uniform1f) X(Uniform2f) X(Uniform3f) X(Uniform1iv) X(Uniform1fv) X(Uniform3fv)            \
  X(UniformMatrix3fv) X(UniformMatrix4fv) X(BindFragDataLocation) X(BindAttribLocation)                           \
  X(TransformFeedbackVaryings) X(BeginTransformFeedback) X(EndTransformFeedback)              \
  /* textures */                                                                              \
  X(GenTextures) X(BindTexture) X(TexImage2D) X(TexParameteri) X(ActiveTexture)               \
  X(DeleteTextures)                                                                           \
  /* fixed function (OpenGL 2.1 compatibility profile only) */                                \
  X(MatrixMode) X(LoadMatrixf) X(LoadIdentity) X(ShadeModel) X(Lightfv) X(Lightf)             \
  X(LightModelfv) X(LightModeli) X(Materialfv) X(Materialf) X(EnableClientState)              \
  X(DisableClientState) X(VertexPointer) X(NormalPointer) X(ColorPointer) X(TexCoordPointer)  \
  X(TexEnvi) X(ColorMaterial)
// clang-format on

struct GlFunctions {
#define PIPEDIFF_GL_MEMBER(name) decltype(&::gl##name) name = nullptr;
  PIPEDIFF_GL_FUNCTIONS(PIPEDIFF_GL_MEMBER)
#undef PIPEDIFF_GL_MEMBER

  // Resolves every entry point through `get_proc`; entry points a context lacks stay null
  // (the fixed-function ones in a core context). Returns how many were found.
  using ProcLoader = void* (*)(const char* name, void* user);
  int load(ProcLoader get_proc, void* user);
};

// Throws InputError naming `call` and the GL error when glGetError reports one.
void check_gl(const GlFunctions& gl, const char* call);

}  // namespace pipediff
