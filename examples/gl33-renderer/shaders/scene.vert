// gl33-renderer's vertex stage: world space to the export's clip space, and the lighting of
// flat and Gouraud shading at the vertices. Defines: SHADING 0 flat, 1 Gouraud, 2 Phong;
// FLAT_AT_VERTEX 1 light a flat face at each vertex (GL keeps the last one's), 0 at its
// centroid with the mean of its corners' colours; CLAMP_PER_VERTEX 1 clamp lit colours here,
// as fixed-function GL does, before they are interpolated.
//
// Every varying goes out times a weight, and the fragment stage divides it back out: the weight
// is w for affine interpolation (linear on the screen), else 1. It comes from a uniform, not a
// define, so that the 1 too is interpolated as GL interpolates everything: pipediff's
// cpu-raster copies that arithmetic (an ulp off 1 at some pixels), which decides the texel
// where a pixel centre lies on a texel edge.
in vec3 position;  // world space
in vec3 normal;
in vec3 face_normal;
in vec3 face_centre;  // the face's centroid
in vec2 uv;
in vec3 base;       // Kd times the vertex colour
in vec3 face_base;  // the mean of the face's corners' bases
in uint id;

uniform mat4 world_to_clip;
uniform int affine;
uniform float shininess;
uniform vec3 specular_colour;

out vec3 v_world;
out vec3 v_normal;
out vec2 v_uv;
out vec3 v_base;
out vec3 v_diffuse;
out vec3 v_specular;
out float v_weight;
flat out vec3 v_face_diffuse;
flat out vec3 v_face_specular;
flat out vec3 v_face_base;
flat out uint v_id;

void main() {
  gl_Position = world_to_clip * vec4(position, 1.0);
#if SHADING == 0 && FLAT_AT_VERTEX == 0
  vec3 colour = face_base;
  Light light = light_at(face_centre, face_normal, shininess);
#elif SHADING == 0
  vec3 colour = base;
  Light light = light_at(position, face_normal, shininess);
#elif SHADING == 1
  vec3 colour = base;
  Light light = light_at(position, normal, shininess);
#else
  vec3 colour = base;
  Light light = Light(vec3(0.0), vec3(0.0));  // lit per fragment
#endif
#if CLAMP_PER_VERTEX == 1 && SHADING != 2
  light.diffuse = clamp(colour * light.diffuse, 0.0, 1.0);
  light.specular = clamp(specular_colour * light.specular, 0.0, 1.0);
#endif
  v_weight = affine == 1 ? gl_Position.w : 1.0;
  v_world = position * v_weight;
  v_normal = normal * v_weight;
  v_uv = uv * v_weight;
  v_base = base * v_weight;
  v_diffuse = light.diffuse * v_weight;
  v_specular = light.specular * v_weight;
  v_face_diffuse = light.diffuse;
  v_face_specular = light.specular;
  v_face_base = colour;
  v_id = id;
}
