// gl33-renderer's vertex stage: world space to the export's clip space, and the lighting of
// flat and Gouraud shading at the vertices. Defines: SHADING 0 flat, 1 Gouraud, 2 Phong;
// FLAT_AT_VERTEX 1 light a flat face at each vertex (GL keeps the last one's), 0 at its
// centroid with the mean of its corners' colours; CLAMP_PER_VERTEX 1 clamp lit colours here,
// as fixed-function GL does, before they are interpolated; EYE_SPACE 1 light in eye
// coordinates, as fixed-function GL does (the lights' uniforms there too, the eye at the origin),
// 0 in world space.
//
// Under affine interpolation (linear on the screen) every varying goes out times w, and the
// fragment stage divides it back out; perspective-correct, the varyings are used as GL
// interpolates them (a colour divided by an interpolated 1 would land a float step off). The
// texture coordinate is (u, v, 0, 1), looked up projectively as fixed-function GL does.
in vec3 position;  // world space
in vec3 normal;
in vec3 face_normal;
in vec3 face_centre;  // the face's centroid
in vec4 texcoord;  // the array holds u and v; GL supplies 0 and q = 1
in vec3 base;       // Kd times the vertex colour
in vec3 face_base;  // the mean of the face's corners' bases
in uint id;

uniform mat4 world_to_clip;
uniform mat4 world_to_view;  // GL_MODELVIEW
uniform mat3 normal_matrix;  // its inverse transpose
uniform int affine;
uniform float shininess;
uniform vec3 specular_colour;

out vec3 v_world;
out vec3 v_normal;
out vec4 v_texcoord;
out vec3 v_base;
out vec3 v_diffuse;
out vec3 v_specular;
out float v_weight;
flat out vec3 v_face_diffuse;
flat out vec3 v_face_specular;
flat out vec3 v_face_base;
flat out uint v_id;

// A world point or normal where it is lit.
#if EYE_SPACE == 1
vec3 lit_point(vec3 p) { return (world_to_view * vec4(p, 1.0)).xyz; }
vec3 lit_normal(vec3 n) { return normal_matrix * n; }
#else
vec3 lit_point(vec3 p) { return p; }
vec3 lit_normal(vec3 n) { return n; }
#endif

void main() {
  gl_Position = world_to_clip * vec4(position, 1.0);
  // Where flat and Gouraud shading light: the face's centroid or last vertex, or each vertex.
#if SHADING == 0 && FLAT_AT_VERTEX == 0
  vec3 colour = face_base, point = lit_point(face_centre), towards = lit_normal(face_normal);
#elif SHADING == 0
  vec3 colour = base, point = lit_point(position), towards = lit_normal(face_normal);
#else
  vec3 colour = base, point = lit_point(position), towards = lit_normal(normal);
#endif
#if SHADING == 2
  Light light = Light(vec3(0.0), vec3(0.0));  // lit per fragment
#elif CLAMP_PER_VERTEX == 1 && AMBIENT_ADDED == 1
  Light light = colours_at(point, towards, shininess, colour, specular_colour);
  light.diffuse = clamp(light.diffuse, 0.0, 1.0);
  light.specular = clamp(light.specular, 0.0, 1.0);
#else
  Light light = light_at(point, towards, shininess);
#if CLAMP_PER_VERTEX == 1
  light.diffuse = clamp(colour * light.diffuse, 0.0, 1.0);
  light.specular = clamp(specular_colour * light.specular, 0.0, 1.0);
#endif
#endif
  v_weight = affine == 1 ? gl_Position.w : 1.0;
  v_world = lit_point(position) * v_weight;
  v_normal = lit_normal(normal) * v_weight;
  v_texcoord = texcoord * v_weight;
  v_base = base * v_weight;
  v_diffuse = light.diffuse * v_weight;
  v_specular = light.specular * v_weight;
  v_face_diffuse = light.diffuse;
  v_face_specular = light.specular;
  v_face_base = colour;
  v_id = id;
}
