// The lighting equation of notes 5: the GLSL twin of reference/shading/lighting.cpp, which
// explains each term. The rules arrive as defines (program.h): SPECULAR_RULE 0 reflected ray,
// 1 half vector; FALLOFF_RULE 0 inverse square, 1 GL attenuation; AMBIENT_RULE 0 floor, 1 add.
const int max_lights = 8;
const float pi = 3.14159265358979;
uniform int light_count;
uniform vec3 light_position[max_lights];
uniform vec3 light_colour[max_lights];
uniform float light_strength[max_lights];
uniform vec3 light_attenuation[max_lights];  // kc, kl, kq
uniform vec3 eye;  // the camera position
uniform float ambient;

struct LightTerms {
  vec3 diffuse;   // multiplies the base colour
  vec3 specular;  // multiplies Ks
};

// notes 5.3: cos^n, none where the cosine is not positive (n = 0 included).
float highlight(float cosine, float n) { return cosine > 0.0 ? pow(cosine, n) : 0.0; }

float proximity(int i, float distance) {
#if FALLOFF_RULE == 1
  vec3 k = light_attenuation[i];
  return 1.0 / (k.x + k.y * distance + k.z * distance * distance);
#else
  return light_strength[i] / (4.0 * pi * distance * distance);  // notes 5.1
#endif
}

// What light i gives a point with unit normal n: falloff times incidence (5.1, 5.2) and falloff
// times the highlight (5.3), each light_colour[i]'s factor; none where the light is at the point.
vec2 light_factors(int i, vec3 position, vec3 n, vec3 to_eye, float shininess) {
  vec3 to_light = light_position[i] - position;
  float distance = length(to_light);
  if (!(distance > 0.0)) return vec2(0.0);
  vec3 l = to_light / distance;
  float falloff = proximity(i, distance);
  float n_dot_l = dot(n, l);
  float shine = 0.0;
#if SPECULAR_RULE == 0
  vec3 r = -l - 2.0 * dot(-l, n) * n;  // notes 5.3: r = i - 2 (i.n) n
  shine = highlight(dot(r, to_eye), shininess);
#else
  if (n_dot_l > 0.0) {
    vec3 h = normalize(l + to_eye);
    shine = highlight(dot(n, h), shininess);
  }
#endif
  return vec2(falloff * max(0.0, n_dot_l), falloff * shine);
}

LightTerms light_point(vec3 position, vec3 normal, float shininess) {
  LightTerms terms = LightTerms(vec3(0.0), vec3(0.0));
  vec3 n = normalize(normal);
  vec3 to_eye = normalize(eye - position);
  for (int i = 0; i < light_count; ++i) {
    vec2 f = light_factors(i, position, n, to_eye, shininess);
    terms.diffuse += light_colour[i] * f.x;
    terms.specular += light_colour[i] * f.y;
  }
#if AMBIENT_RULE == 0
  terms.diffuse = max(terms.diffuse, vec3(ambient));  // notes 5.4: a floor
#else
  terms.diffuse += vec3(ambient);
#endif
  return terms;
}

// Fixed-function GL's colours of a lit vertex with the ambient added, summed in its order
// (lighting.cpp, gl_vertex_colours): base a, then light by light (P D) (L base); (P S) (L Ks).
struct VertexColours {
  vec3 primary;
  vec3 secondary;
};
VertexColours vertex_colours(vec3 position, vec3 normal, float shininess, vec3 base, vec3 ks) {
  VertexColours colours = VertexColours(base * ambient, vec3(0.0));
  vec3 n = normalize(normal);
  vec3 to_eye = normalize(eye - position);
  for (int i = 0; i < light_count; ++i) {
    vec2 f = light_factors(i, position, n, to_eye, shininess);
    colours.primary += f.x * (light_colour[i] * base);
    colours.secondary += f.y * (light_colour[i] * ks);
  }
  return colours;
}
