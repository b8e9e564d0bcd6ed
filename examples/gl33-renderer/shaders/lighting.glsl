// The lighting equation of notes 5.1 to 5.4 with the terms the export's "lighting" names, for
// one point: diffuse light, which multiplies the surface's colour, and specular light, which
// multiplies Ks. Defines (put in front by draw.cpp): HALF_VECTOR 1 (N.H)^n where N.L > 0, 0 the
// reflected ray's (R.V)^n; ATTENUATION 1 for 1 / (kc + kl d + kq d^2), 0 for S / (4 pi d^2);
// AMBIENT_ADDED 1 to add the ambient level, 0 to hold the diffuse light at least at it. The
// terms are summed in the order docs/pipelines.md writes them, as pipediff's GL pipelines and
// cpu-raster sum them: another order moves a colour by a step here and there.
const int most_lights = 32;
uniform int light_count;
uniform vec3 light_position[most_lights];
uniform vec3 light_colour[most_lights];
uniform float light_strength[most_lights];
uniform vec3 light_attenuation[most_lights];
uniform vec3 eye;
uniform float ambient;

struct Light {
  vec3 diffuse;
  vec3 specular;
};

// The cosine to the power n where it is positive, else nothing; so also for n = 0.
float shine(float cosine, float n) { return cosine > 0.0 ? pow(cosine, n) : 0.0; }

float falloff(int i, float d) {
#if ATTENUATION == 1
  vec3 k = light_attenuation[i];
  return 1.0 / (k.x + k.y * d + k.z * d * d);
#else
  return light_strength[i] / (4.0 * 3.14159265358979 * d * d);
#endif
}

// Light i at the point: falloff times max(0, n.l), and falloff times the highlight.
vec2 factors(int i, vec3 point, vec3 n, vec3 v, float exponent) {
  vec3 to_light = light_position[i] - point;
  float d = length(to_light);
  if (!(d > 0.0)) return vec2(0.0);  // a light in the surface lights nothing
  vec3 l = to_light / d;
  float f = falloff(i, d);
  float n_dot_l = dot(n, l);
  float s = 0.0;
#if HALF_VECTOR == 1
  if (n_dot_l > 0.0) s = shine(dot(n, normalize(l + v)), exponent);
#else
  vec3 r = -l - 2.0 * dot(-l, n) * n;  // the ray from the light, reflected
  s = shine(dot(r, v), exponent);
#endif
  return vec2(f * max(0.0, n_dot_l), f * s);
}

Light light_at(vec3 point, vec3 normal, float exponent) {
  Light sum = Light(vec3(0.0), vec3(0.0));
  vec3 n = normalize(normal);
  vec3 v = normalize(eye - point);
  for (int i = 0; i < light_count; ++i) {
    vec2 f = factors(i, point, n, v, exponent);
    sum.diffuse += light_colour[i] * f.x;
    sum.specular += light_colour[i] * f.y;
  }
#if AMBIENT_ADDED == 1
  sum.diffuse += vec3(ambient);
#else
  sum.diffuse = max(sum.diffuse, vec3(ambient));
#endif
  return sum;
}

// A vertex's colours as fixed-function GL sums them with the ambient added (clamp per-vertex):
// the surface's colour times the ambient first, then light by light f.x (colour surface) into
// the diffuse and f.y (colour Ks) into the specular.
Light colours_at(vec3 point, vec3 normal, float exponent, vec3 surface, vec3 ks) {
  Light sum = Light(surface * ambient, vec3(0.0));
  vec3 n = normalize(normal);
  vec3 v = normalize(eye - point);
  for (int i = 0; i < light_count; ++i) {
    vec2 f = factors(i, point, n, v, exponent);
    sum.diffuse += f.x * (light_colour[i] * surface);
    sum.specular += f.y * (light_colour[i] * ks);
  }
  return sum;
}
