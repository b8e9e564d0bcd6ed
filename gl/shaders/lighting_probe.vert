// Evaluates light_point once per vertex and captures the result by transform feedback, so a
// test can hold the GLSL lighting equation against the C++ one on the same inputs.
in vec3 position;
in vec3 normal;
in float probe_shininess;
out vec3 probe_diffuse;
out vec3 probe_specular;

void main() {
  LightTerms light = light_point(position, normal, probe_shininess);
  probe_diffuse = light.diffuse;
  probe_specular = light.specular;
  gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
}
