// gl-shader's fragment stage: texturing, Phong lighting (notes 5.6), the colour rule, and the
// scene-wide primitive id. The id arrives as a flat vertex attribute rather than through
// gl_PrimitiveID: Mesa 22.3's softpipe draws nothing when a fragment shader reads that.
// Under affine interpolation each varying arrives times v_weight (see raster.vert), divided out
// first (unweighted). Defines as in
// raster.vert, and TEXTURE_RULE 0 the notes' floor(uv * size), 1 GL nearest, 2 GL bilinear;
// COLOUR_RULE 0 clamp and truncate (here, into integers), 1 GL's own conversion (a normalised
// attachment); UNLIT 1 for OBJ lines and points, drawn in their base colour.
in vec3 v_world;
in vec3 v_normal;
in vec4 v_texcoord;
in vec3 v_base;
in vec3 v_primary;
in vec3 v_secondary;
in float v_weight;

uniform int affine;  // 1 affine, 0 perspective-correct
uniform float shininess;
uniform vec3 material_specular;
uniform int has_texture;            // per material
uniform int clamp_texture;          // per material: coordinates held to [0, 1] (MTL -clamp on)
uniform sampler2D diffuse_texture;  // uploaded bottom row first: t = v
flat in uint v_primitive;
flat in vec3 v_flat_primary;
flat in vec3 v_flat_secondary;
flat in vec3 v_flat_base;

#if COLOUR_RULE == 1
layout(location = 0) out vec4 colour;  // GL converts it to bytes: the attachment is normalised
#else
layout(location = 0) out uvec4 colour;  // the notes' truncation, into an integer attachment
#endif
layout(location = 1) out uint primitive;

vec3 unweighted(vec3 v) { return affine == 1 ? v / v_weight : v; }

vec3 texel() {
  if (has_texture == 0) return vec3(1.0);
#if TEXTURE_RULE == 0
  vec2 uv = affine == 1 ? v_texcoord.xy / v_weight : v_texcoord.xy;
  ivec2 size = textureSize(diffuse_texture, 0);
  vec2 wrapped = clamp_texture == 1 ? clamp(uv, 0.0, 1.0) : fract(uv);
  ivec2 from_top = min(ivec2(vec2(wrapped.x, 1.0 - wrapped.y) * vec2(size)), size - 1);
  return texelFetch(diffuse_texture, ivec2(from_top.x, size.y - 1 - from_top.y), 0).rgb;
#else
  // GL's lookup at (s / q, t / q), as fixed-function GL makes it: q is 1 at the corners (w under
  // affine interpolation), interpolated as s and t are.
  return textureProj(diffuse_texture, v_texcoord).rgb;
#endif
}

void main() {
#if SHADING == 0
  vec3 primary = v_flat_primary;
  vec3 secondary = v_flat_secondary;
  vec3 base = v_flat_base * texel();
#else
  vec3 primary = unweighted(v_primary);
  vec3 secondary = unweighted(v_secondary);
  vec3 base = unweighted(v_base) * texel();
#endif
  vec3 lit;
#if UNLIT == 1
  lit = unweighted(v_base);  // OBJ lines and points: their colour, unlit (cpu_raster.cpp)
#elif SHADING == 2
  LightTerms light = light_point(unweighted(v_world), unweighted(v_normal), shininess);
  lit = base * light.diffuse + material_specular * light.specular;
#elif CLAMP_PER_VERTEX == 1
  lit = texel() * primary + secondary;
#else
  lit = base * primary + material_specular * secondary;
#endif
#if COLOUR_RULE == 1
  colour = vec4(lit, 1.0);  // clamped to [0, 1] and rounded to bytes by GL (GL 4.6, 2.3.5.2)
#else
  colour = uvec4(uvec3(clamp(lit, 0.0, 1.0) * 255.0), 255u);
#endif
  primitive = v_primitive;
}
