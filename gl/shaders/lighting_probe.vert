// Evaluates light_point and vertex_colours once per vertex and captures the results by
// transform feedback, so a test can hold the GLSL lighting equation against the C++ one on the
// same inputs.
in vec3 position;
in vec3 normal;
in float probe_shininess;
uniform vec3 probe_base;  // the material's colours, for vertex_colours
uniform vec3 probe_ks;
out vec3 probe_diffuse;
out vec3 probe_specular;
out vec3 probe_primary;
out vec3 probe_secondary;

void main() {
  LightTerms light = light_point(position, normal, probe_shininess);
  probe_diffuse = light.diffuse;
  probe_specular = light.specular;
  VertexColours colours = vertex_colours(position, normal, probe_shininess, probe_base, probe_ks);
  probe_primary = colours.primary;
  probe_secondary = colours.secondary;
  gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
}
