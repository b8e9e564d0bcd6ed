// The lighting equation is written twice, in C++ (reference/shading/lighting.cpp) and in GLSL
// (gl/shaders/lighting.glsl). Here both evaluate the same random inputs under every combination
// of the lighting rules, the GLSL side through transform feedback, and must agree: the light at a
// point, and fixed-function GL's colours of a vertex summed in its order.
#include <gtest/gtest.h>

#include <random>

#include "platform/framebuffer.h"
#include "platform/gl_context.h"
#include "shader/program.h"
#include "shader/shader_sources.h"
#include "shading/lighting.h"

using namespace pipediff;

namespace {

struct ProbeInput {
  glm::vec3 position, normal;
  float shininess;
};

struct ProbeOutput {
  glm::vec3 diffuse, specular, primary, secondary;
};

// The material the probes' vertex colours are made with.
constexpr glm::vec3 probe_base(0.8f, 0.45f, 0.3f), probe_ks(0.25f, 0.5f, 0.7f);

std::vector<ProbeOutput> run_glsl(const GlFunctions& gl, const Scene& scene,
                                  const PipelineRules& rules,
                                  const std::vector<ProbeInput>& inputs) {
  const Program program(gl, shader_sources::lighting_probe_vert, nullptr, lighting_defines(rules),
                        {"position", "normal", "probe_shininess"},
                        {"probe_diffuse", "probe_specular", "probe_primary", "probe_secondary"});
  program.use();
  program.set("probe_base", probe_base);
  program.set("probe_ks", probe_ks);
  program.set_lighting(scene.lights, scene.camera.position, scene.settings.ambient);
  GLuint vertex_array = 0, buffers[2] = {0, 0};
  gl.GenVertexArrays(1, &vertex_array);
  gl.BindVertexArray(vertex_array);
  gl.GenBuffers(2, buffers);
  gl.BindBuffer(GL_ARRAY_BUFFER, buffers[0]);
  gl.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(inputs.size() * sizeof(ProbeInput)), inputs.data(),
                GL_STATIC_DRAW);
  const GLsizei stride = sizeof(ProbeInput);
  gl.EnableVertexAttribArray(0);
  gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride,
                         reinterpret_cast<void*>(offsetof(ProbeInput, position)));
  gl.EnableVertexAttribArray(1);
  gl.VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride,
                         reinterpret_cast<void*>(offsetof(ProbeInput, normal)));
  gl.EnableVertexAttribArray(2);
  gl.VertexAttribPointer(2, 1, GL_FLOAT, GL_FALSE, stride,
                         reinterpret_cast<void*>(offsetof(ProbeInput, shininess)));
  gl.BindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, buffers[1]);
  gl.BufferData(GL_TRANSFORM_FEEDBACK_BUFFER, GLsizeiptr(inputs.size() * sizeof(ProbeOutput)),
                nullptr, GL_STATIC_READ);
  gl.BindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, buffers[1]);
  gl.Enable(GL_RASTERIZER_DISCARD);
  gl.BeginTransformFeedback(GL_POINTS);
  gl.DrawArrays(GL_POINTS, 0, GLsizei(inputs.size()));
  gl.EndTransformFeedback();
  gl.Disable(GL_RASTERIZER_DISCARD);
  std::vector<ProbeOutput> outputs(inputs.size());
  gl.GetBufferSubData(GL_TRANSFORM_FEEDBACK_BUFFER, 0,
                      GLsizeiptr(outputs.size() * sizeof(ProbeOutput)), outputs.data());
  check_gl(gl, "transform feedback");
  gl.DeleteBuffers(2, buffers);
  gl.DeleteVertexArrays(1, &vertex_array);
  return outputs;
}

float relative_error(float a, float b) { return std::abs(a - b) / std::max(1.0f, std::abs(b)); }

}  // namespace

TEST(LightingGlsl, AgreesWithTheCppEquationUnderEveryRuleCombination) {
  std::mt19937 random(11);
  std::uniform_real_distribution<float> coordinate(-2.0f, 2.0f), unit(0.05f, 1.0f);
  Scene scene;
  scene.camera.position = {0.3f, 1.5f, 4.0f};
  scene.settings.ambient = 0.15f;
  for (int i = 0; i < 3; ++i) {
    Light light;
    light.position = {coordinate(random) * 2, 2.0f + unit(random), coordinate(random) * 2};
    light.colour = {unit(random), unit(random), unit(random)};
    light.strength = 10.0f + 20.0f * unit(random);
    light.attenuation = {unit(random), 0.3f * unit(random), 0.2f * unit(random)};
    scene.lights.push_back(light);
  }
  std::vector<ProbeInput> inputs;
  for (int i = 0; i < 500; ++i) {
    // Every tenth probe has an exponent of 0 (an MTL's `Ns 0`, common in real files), where
    // GLSL's pow(0, 0) is undefined: the highlight must still agree.
    inputs.push_back({{coordinate(random), coordinate(random) * 0.5f, coordinate(random)},
                      {coordinate(random), coordinate(random), coordinate(random)},
                      i % 10 == 0 ? 0.0f : 1.0f + 100.0f * unit(random)});
  }

  const auto context = create_gl_context("egl", GlProfile::core_33);
  const Framebuffer target(context->gl(), 1, 1, GL_RGBA8UI, false);  // draws need a framebuffer
  for (Specular specular : {Specular::reflected_ray, Specular::half_vector}) {
    for (Falloff falloff : {Falloff::inverse_square, Falloff::gl_attenuation}) {
      for (Ambient ambient : {Ambient::floor, Ambient::add}) {
        PipelineRules rules;
        rules.specular = specular;
        rules.falloff = falloff;
        rules.ambient = ambient;
        const std::vector<ProbeOutput> glsl = run_glsl(context->gl(), scene, rules, inputs);
        LightingModel model;
        model.lights = &scene.lights;
        model.eye = scene.camera.position;
        model.ambient = scene.settings.ambient;
        model.specular = specular;
        model.falloff = falloff;
        model.ambient_rule = ambient;
        float worst = 0.0f;
        for (std::size_t i = 0; i < inputs.size(); ++i) {
          const LightTerms cpp =
              light_point(model, inputs[i].position, inputs[i].normal, inputs[i].shininess);
          const VertexColours colours =
              gl_vertex_colours(model, inputs[i].position, inputs[i].normal, inputs[i].shininess,
                                probe_base, probe_ks);
          for (int c = 0; c < 3; ++c) {
            worst = std::max({worst, relative_error(glsl[i].diffuse[c], cpp.diffuse[c]),
                              relative_error(glsl[i].specular[c], cpp.specular[c]),
                              relative_error(glsl[i].primary[c], colours.primary[c]),
                              relative_error(glsl[i].secondary[c], colours.secondary[c])});
          }
        }
        EXPECT_LT(worst, 1e-4f) << describe_rules(rules);
      }
    }
  }
}
