// Compiling and linking GLSL, and lighting.glsl's uniforms.
#include "shader/program.h"

#include "base/error.h"
#include "shader/shader_sources.h"

namespace pipediff {
namespace {

// A driver's log on one line, for a one-line error.
std::string one_line(const char* log) {
  std::string text(log);
  for (char& c : text) c = c == '\n' ? ' ' : c;
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

}  // namespace

Program::Program(const GlFunctions& gl, const char* vertex, const char* fragment,
                 const std::string& defines, const std::vector<const char*>& attributes,
                 const std::vector<const char*>& captured)
    : gl_(gl) {
  program_ = gl.CreateProgram();
  const GLuint vs = compile(GL_VERTEX_SHADER, vertex, defines);
  gl.AttachShader(program_, vs);
  GLuint fs = 0;
  if (fragment) {
    fs = compile(GL_FRAGMENT_SHADER, fragment, defines);
    gl.AttachShader(program_, fs);
  }
  for (std::size_t i = 0; i < attributes.size(); ++i)
    gl.BindAttribLocation(program_, GLuint(i), attributes[i]);
  if (!captured.empty()) {
    gl.TransformFeedbackVaryings(program_, GLsizei(captured.size()), captured.data(),
                                 GL_INTERLEAVED_ATTRIBS);
  }
  gl.LinkProgram(program_);
  GLint linked = 0;
  gl.GetProgramiv(program_, GL_LINK_STATUS, &linked);
  gl.DeleteShader(vs);
  if (fs) gl.DeleteShader(fs);
  if (!linked) {
    char log[2048] = {};
    gl.GetProgramInfoLog(program_, sizeof log, nullptr, log);
    throw InputError("OpenGL", 0, std::string("linking the GLSL program failed: ") + one_line(log));
  }
  check_gl(gl, "glLinkProgram");
}

Program::~Program() { gl_.DeleteProgram(program_); }

GLuint Program::compile(GLenum stage, const char* source, const std::string& defines) const {
  const std::string preamble = "#version 330 core\n" + defines + "\n";
  const char* parts[] = {preamble.c_str(), shader_sources::lighting_glsl, source};
  const GLuint shader = gl_.CreateShader(stage);
  gl_.ShaderSource(shader, 3, parts, nullptr);
  gl_.CompileShader(shader);
  GLint compiled = 0;
  gl_.GetShaderiv(shader, GL_COMPILE_STATUS, &compiled);
  if (!compiled) {
    char log[2048] = {};
    gl_.GetShaderInfoLog(shader, sizeof log, nullptr, log);
    throw InputError("OpenGL", 0,
                     std::string(stage == GL_VERTEX_SHADER ? "vertex" : "fragment") +
                         " shader failed to compile: " + one_line(log));
  }
  return shader;
}

std::string lighting_defines(const PipelineRules& rules) {
  return "#define SPECULAR_RULE " + std::to_string(int(rules.specular)) +
         "\n#define FALLOFF_RULE " + std::to_string(int(rules.falloff)) +
         "\n#define AMBIENT_RULE " + std::to_string(int(rules.ambient)) + "\n";
}

void Program::set_lighting(const std::vector<Light>& lights, glm::vec3 eye, float ambient) const {
  constexpr std::size_t max_lights = 8;  // lighting.glsl's max_lights
  if (lights.size() > max_lights) {
    throw InputError("the scene has " + std::to_string(lights.size()) +
                     " lights; the GL pipelines take at most 8");
  }
  std::vector<float> positions, colours, strengths, attenuations;
  for (const Light& light : lights) {
    positions.insert(positions.end(), {light.position.x, light.position.y, light.position.z});
    colours.insert(colours.end(), {light.colour.r, light.colour.g, light.colour.b});
    strengths.push_back(light.strength);
    attenuations.insert(attenuations.end(),
                        {light.attenuation.x, light.attenuation.y, light.attenuation.z});
  }
  const GLsizei count = GLsizei(lights.size());
  set("light_count", int(count));
  if (count > 0) {
    gl_.Uniform3fv(uniform("light_position"), count, positions.data());
    gl_.Uniform3fv(uniform("light_colour"), count, colours.data());
    gl_.Uniform1fv(uniform("light_strength"), count, strengths.data());
    gl_.Uniform3fv(uniform("light_attenuation"), count, attenuations.data());
  }
  set("eye", eye);
  set("ambient", ambient);
  check_gl(gl_, "glUniform (lighting)");
}

}  // namespace pipediff
