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

LightTerms light_point(vec3 position, vec3 normal, float shininess) {
  LightTerms terms = LightTerms(vec3(0.0), vec3(0.0));
  vec3 n = normalize(normal);
  vec3 to_eye = normalize(eye - position);
  for (int i = 0; i < light_count; ++i) {
    vec3 to_light = light_position[i] - position;
    float distance = length(to_light);
    if (!(distance > 0.0)) continue;
    vec3 l = to_light / distance;
    float falloff = proximity(i, distance);
    float n_dot_l = dot(n, l);
    terms.diffuse += light_colour[i] * (falloff * max(0.0, n_dot_l));  // notes 5.2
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
    terms.specular += light_colour[i] * (falloff * shine);
  }
#if AMBIENT_RULE == 0
  terms.diffuse = max(terms.diffuse, vec3(ambient));  // notes 5.4: a floor
#else
  terms.diffuse += vec3(ambient);
#endif
  return terms;
}
