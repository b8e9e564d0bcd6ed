// GLSL programs: compiled from the embedded sources with a preamble of defines, errors
// reported with the driver's log. Also lighting.glsl's rule defines and its uniforms, set from
// the scene.
#pragma once

#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "pipeline/rules.h"
#include "platform/gl_functions.h"
#include "scene/scene.h"

namespace pipediff {

// lighting.glsl's defines for the three lighting rules: SPECULAR_RULE, FALLOFF_RULE and
// AMBIENT_RULE, each the rule's value (0 the notes', 1 GL's).
std::string lighting_defines(const PipelineRules& rules);

class Program {
 public:
  // `vertex` and `fragment` (may be null: no fragment stage) are shader sources; each gets
  // "#version 330 core", `defines`, then lighting.glsl in front of it. `captured` names
  // vertex outputs for transform feedback; `attributes` are bound to locations 0, 1, ...
  Program(const GlFunctions& gl, const char* vertex, const char* fragment,
          const std::string& defines, const std::vector<const char*>& attributes,
          const std::vector<const char*>& captured = {});
  ~Program();
  Program(const Program&) = delete;
  Program& operator=(const Program&) = delete;

  void use() const { gl_.UseProgram(program_); }
  GLint uniform(const char* name) const { return gl_.GetUniformLocation(program_, name); }
  void set(const char* name, int value) const { gl_.Uniform1i(uniform(name), value); }
  void set(const char* name, float value) const { gl_.Uniform1f(uniform(name), value); }
  void set(const char* name, glm::vec2 v) const { gl_.Uniform2f(uniform(name), v.x, v.y); }
  void set(const char* name, glm::vec3 v) const { gl_.Uniform3f(uniform(name), v.x, v.y, v.z); }

  // lighting.glsl's uniforms: the lights, the eye and ambient, in the space the program lights in
  // (world space, or eye coordinates with the eye at the origin).
  void set_lighting(const std::vector<Light>& lights, glm::vec3 eye, float ambient) const;

 private:
  GLuint compile(GLenum stage, const char* source, const std::string& defines) const;

  const GlFunctions& gl_;
  GLuint program_ = 0;
};

}  // namespace pipediff
