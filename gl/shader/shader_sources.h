// The GLSL sources of gl/shaders, embedded at build time (gl/embed_shaders.cmake). Each shader
// is compiled as "#version 330 core", its defines, lighting.glsl, then the file itself.
#pragma once

namespace pipediff::shader_sources {

extern const char* const lighting_glsl;
extern const char* const raster_vert;
extern const char* const raster_frag;
extern const char* const lighting_probe_vert;

}  // namespace pipediff::shader_sources
