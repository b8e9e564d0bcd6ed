// gl33-renderer's fragment stage: the texture, Phong shading's lighting, the colour and the
// primitive id. Defines as scene.vert's, and NOTES_TEXEL 1 for the notes' nearest texel
// (floor(u W), floor((1 - v) H) from the top), 0 for GL's sampler; INTEGER_COLOUR 1 to clamp
// and truncate here into an integer attachment, 0 to let GL clamp and round into a normalised
// one; UNLIT 1 for OBJ lines and points, drawn in their base colour.
in vec3 v_world;
in vec3 v_normal;
in vec4 v_texcoord;
in vec3 v_base;
in vec3 v_diffuse;
in vec3 v_specular;
in float v_weight;
flat in vec3 v_face_diffuse;
flat in vec3 v_face_specular;
flat in vec3 v_face_base;
flat in uint v_id;

uniform int affine;
uniform float shininess;
uniform vec3 specular_colour;
uniform int textured;
uniform int clamped;  // the material's coordinates are held to [0, 1]
uniform sampler2D diffuse_map;  // uploaded bottom row first, so t is v

#if INTEGER_COLOUR == 1
layout(location = 0) out uvec4 colour;
#else
layout(location = 0) out vec4 colour;
#endif
layout(location = 1) out uint id;

// A varying as GL interpolated it; under affine interpolation, divided by the interpolated w.
vec3 unweighted(vec3 v) { return affine == 1 ? v / v_weight : v; }

vec3 texel() {
  if (textured == 0) return vec3(1.0);
#if NOTES_TEXEL == 1
  vec2 uv = affine == 1 ? v_texcoord.xy / v_weight : v_texcoord.xy;
  ivec2 size = textureSize(diffuse_map, 0);
  vec2 st = clamped == 1 ? clamp(uv, 0.0, 1.0) : fract(uv);
  ivec2 from_top = min(ivec2(vec2(st.x, 1.0 - st.y) * vec2(size)), size - 1);
  return texelFetch(diffuse_map, ivec2(from_top.x, size.y - 1 - from_top.y), 0).rgb;
#else
  return textureProj(diffuse_map, v_texcoord).rgb;  // (s / q, t / q), as fixed-function GL
#endif
}

void main() {
  vec3 map = texel();
#if UNLIT == 1
  vec3 lit = unweighted(v_base);
#elif SHADING == 2
  Light light = light_at(unweighted(v_world), unweighted(v_normal), shininess);
  vec3 lit = unweighted(v_base) * map * light.diffuse + specular_colour * light.specular;
#else
#if SHADING == 0
  vec3 diffuse = v_face_diffuse, specular = v_face_specular, surface = v_face_base * map;
#else
  vec3 diffuse = unweighted(v_diffuse), specular = unweighted(v_specular);
  vec3 surface = unweighted(v_base) * map;
#endif
#if CLAMP_PER_VERTEX == 1
  vec3 lit = map * diffuse + specular;
#else
  vec3 lit = surface * diffuse + specular_colour * specular;
#endif
#endif
#if INTEGER_COLOUR == 1
  colour = uvec4(uvec3(clamp(lit, 0.0, 1.0) * 255.0), 255u);
#else
  colour = vec4(lit, 1.0);
#endif
  id = v_id;
}
