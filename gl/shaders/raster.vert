// gl-shader's vertex stage: the notes' camera (2.3) and projection (3.4), and the lighting of
// flat and Gouraud shading. The rules and the shading mode arrive as defines (gl_shader.cpp):
// SHADING 0 flat, 1 Gouraud, 2 Phong; MATRIX_TRANSFORM (transform rule) 1 GL's one matrix and
// lighting in eye coordinates, as fixed-function GL lights (pipeline/eye_space.h: the lights'
// uniforms are then in eye coordinates, the eye at the origin), 0 the notes' steps and world space; FLAT_AT_VERTEX (flat rule) 1 light at the vertex (the last one is used), 0 at
// the centroid; CLAMP_PER_VERTEX (colour rule round-even) 1 GL clamps lit colours per vertex.
// Affine interpolation (the notes' rakes) without `noperspective`: each varying goes out times
// w together with w itself, both interpolated perspective-correctly; their ratio in the
// fragment stage is linear in screen space. (On Mesa 22.3, llvmpipe and softpipe alike,
// `noperspective` varyings came out wrong on triangles reaching off screen: the sphere's
// floor turned black, and was right with the whole floor in view.) Perspective-correct
// interpolation uses the varyings as GL interpolates them: a value the same at every corner
// divided by an interpolated 1 would land a float step off it, where a plain varying (as
// gl-fixed's colours) keeps it within one rounding.
in vec3 position;
in vec3 normal;
in vec3 face_normal;
in vec3 face_centre;
in vec4 texcoord;  // (u, v, 0, 1): the array holds u and v, GL supplies r = 0 and q = 1
in vec3 base;
in vec3 face_base;     // the mean of the triangle's corners' bases (flat at the centroid)
in uint primitive_id;  // the triangle's scene-wide index

uniform vec3 camera_position;
uniform mat3 orientation;  // C = [r u f]
uniform float focal_length;
uniform float pixel_scale;  // f times pixels per unit
uniform vec2 viewport;
uniform vec2 depth_ab;
uniform mat4 model_view_projection;
uniform mat4 model_view;     // world to eye coordinates
uniform mat3 normal_matrix;  // its inverse transpose, for normals
uniform float shininess;
uniform vec3 material_specular;
// The interpolation rule alone stays a uniform (one program for both, the fragment stage
// branching on it): the weight is divided out under affine interpolation only.
uniform int affine;  // 1 affine, 0 perspective-correct

out vec3 v_world;  // the point lit: in world space, or eye coordinates under MATRIX_TRANSFORM
out vec3 v_normal;
out vec4 v_texcoord;  // (s, t, r, q), looked up projectively as fixed-function GL does
out vec3 v_base;
out vec3 v_primary;    // flat and Gouraud: diffuse light (or base * it, clamped)
out vec3 v_secondary;  // flat and Gouraud: specular light (or Ks * it, clamped)
flat out uint v_primitive;
flat out vec3 v_flat_primary;  // flat shading: the provoking (last) vertex's values
flat out vec3 v_flat_secondary;
flat out vec3 v_flat_base;
out float v_weight;  // w for affine interpolation (else 1, unused)

void main() {
  vec3 c = (position - camera_position) * orientation;  // notes 2.3: (p - position) C
  float w = focal_length - c.z;                          // notes 3.4: f + |z| in front
  // Where the vertex is lit: world space, or GL's eye coordinates (the face's centre and normal,
  // made in world space, carried there as well).
#if MATRIX_TRANSFORM == 1
  gl_Position = model_view_projection * vec4(position, 1.0);
  vec3 lit_position = (model_view * vec4(position, 1.0)).xyz;
  vec3 lit_normal = normal_matrix * normal;
  vec3 lit_face_normal = normal_matrix * face_normal;
  vec3 lit_face_centre = (model_view * vec4(face_centre, 1.0)).xyz;
#else
  vec3 lit_position = position, lit_normal = normal;
  vec3 lit_face_normal = face_normal, lit_face_centre = face_centre;
  gl_Position = vec4(2.0 * pixel_scale * c.x / viewport.x + w / viewport.x,
                     2.0 * pixel_scale * c.y / viewport.y - w / viewport.y,
                     depth_ab.x * c.z + depth_ab.y, w);
#endif
  vec3 primary = vec3(0.0), secondary = vec3(0.0);
  // Flat shading colours the face once too: with the provoking vertex's base (GL_FLAT), or
  // with the corners' mean at the centroid. Gouraud and Phong colour each vertex.
#if SHADING == 0 && FLAT_AT_VERTEX == 0
  vec3 shading_base = face_base;
#else
  vec3 shading_base = base;
#endif
  // Where flat and Gouraud shading light (notes 5.5): each vertex, or the face once.
#if SHADING == 1
  vec3 shaded_point = lit_position, shaded_normal = lit_normal;
#elif SHADING == 0 && FLAT_AT_VERTEX == 1
  vec3 shaded_point = lit_position, shaded_normal = lit_face_normal;
#elif SHADING == 0
  vec3 shaded_point = lit_face_centre, shaded_normal = lit_face_normal;
#endif
#if SHADING != 2 && CLAMP_PER_VERTEX == 1 && AMBIENT_RULE == 1
  // Fixed-function GL's colours, summed in its order, clamped as it clamps a vertex's.
  VertexColours colours =
      vertex_colours(shaded_point, shaded_normal, shininess, shading_base, material_specular);
  primary = clamp(colours.primary, 0.0, 1.0);
  secondary = clamp(colours.secondary, 0.0, 1.0);
#elif SHADING != 2
  LightTerms light = light_point(shaded_point, shaded_normal, shininess);
  primary = light.diffuse;
  secondary = light.specular;
#if CLAMP_PER_VERTEX == 1
  primary = clamp(shading_base * light.diffuse, 0.0, 1.0);
  secondary = clamp(material_specular * light.specular, 0.0, 1.0);
#endif
#endif
  v_weight = affine == 1 ? w : 1.0;
  v_world = lit_position * v_weight;
  v_normal = lit_normal * v_weight;
  v_texcoord = texcoord * v_weight;
  v_base = base * v_weight;
  v_primary = primary * v_weight;
  v_secondary = secondary * v_weight;
  v_primitive = primitive_id;
  v_flat_primary = primary;
  v_flat_secondary = secondary;
  v_flat_base = shading_base;
}
