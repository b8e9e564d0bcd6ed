// Rounding ties: where a lit colour sits on a half step of 255 (an ambient of 0.1 is 25.5 in
// float), the last bit of the arithmetic before it picks the byte. Each case is built by hand,
// its bytes worked out here, in float, a rounding at a time, from GL's rule and the arithmetic
// llvmpipe does for it; every raster pipeline must give exactly those bytes.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "render_with.h"
#include "scene/camera.h"

using namespace pipediff;
using test::render_with;

namespace {

// GL's conversion of a colour channel to a byte: round to nearest, halves to even (llvmpipe
// rounds halves to even; 25.5 and 26.5 both go to 26).
int gl_byte(float channel) { return int(std::nearbyint(channel * 255.0f)); }

// llvmpipe's perspective-correct value of an attribute that is `a` at every corner of a triangle
// whose corners share one w (a face seen face on): the planes of a / w and of 1 / w are then flat,
// exact at every pixel, and the fragment multiplies by 1 over the second, so each pixel is
// (a (1/w)) (1 / (1/w)), each step rounded to float. Not a, in general.
float interpolated_constant(float a, float w) {
  const float one_over_w = 1.0f / w;
  const float plane = a * one_over_w;
  return plane * (1.0f / one_over_w);
}

// A square of side 2 `half` at depth z (camera space looking down -z), facing the camera, with
// corner texture coordinates `uv` (counter-clockwise from the bottom left), in `material`.
void add_square(Scene& scene, glm::vec2 centre, float half, float z, int material,
                const std::array<glm::vec2, 4>& uv) {
  Mesh& mesh = scene.meshes[0];
  const int p = int(mesh.positions.size()), t = int(mesh.uvs.size());
  mesh.positions.push_back({centre.x - half, centre.y - half, z});
  mesh.positions.push_back({centre.x + half, centre.y - half, z});
  mesh.positions.push_back({centre.x + half, centre.y + half, z});
  mesh.positions.push_back({centre.x - half, centre.y + half, z});
  for (glm::vec2 c : uv) mesh.uvs.push_back(c);
  mesh.normals = {{0, 0, 1}};
  mesh.triangles.push_back(
      {{Corner{p, t, 0}, Corner{p + 1, t + 1, 0}, Corner{p + 2, t + 2, 0}}, material});
  mesh.triangles.push_back(
      {{Corner{p, t, 0}, Corner{p + 2, t + 2, 0}, Corner{p + 3, t + 3, 0}}, material});
}

constexpr std::array<glm::vec2, 4> unit_uv = {glm::vec2(0, 0), glm::vec2(1, 0), glm::vec2(1, 1),
                                              glm::vec2(0, 1)};

// A camera at the origin looking down -z (world space is camera space: the modelview is the
// identity), f = 1, the ambient given, and one light far behind the squares (which face +z, the
// camera), so that they are lit by the ambient term alone.
Scene face_on_scene(float ambient) {
  Scene scene;
  scene.camera.position = {0, 0, 0};
  scene.camera.orientation = glm::mat3(1.0f);
  scene.camera.focal_length = 1.0f;
  scene.camera.plane_height = 1.0f;
  scene.settings.ambient = ambient;
  scene.lights.push_back({{0.3f, 0.5f, -1000.0f}, glm::vec3(1.0f), 1.0f, gl_attenuation_for(1.0f)});
  scene.meshes.emplace_back();
  scene.instances.push_back({0, glm::mat4(1.0f)});
  return scene;
}

// The view of a 2 x 2 quad at the origin facing +z: the camera at (1.5, 0.8, 2.5)
// looking at its centre, the light behind it at (0.3, 0.5, -2), Kd 1, ambient 0.1.
Scene angled_quad() {
  Scene scene = face_on_scene(0.1f);
  scene.lights[0].position = {0.3f, 0.5f, -2.0f};
  scene.camera.position = {1.5f, 0.8f, 2.5f};
  look_at(scene.camera, {0, 0, 0});
  scene.camera.plane_height = 0.9f;
  Material white;
  white.diffuse = glm::vec3(1.0f);
  white.specular = glm::vec3(0.0f);
  scene.materials.push_back(white);
  add_square(scene, {0, 0}, 1.0f, 0.0f, 0, unit_uv);
  return scene;
}

RenderRequest gl_request(int width, int height, Shading shading) {
  RenderRequest request;
  request.width = width;
  request.height = height;
  request.shading = shading;
  request.rules = gl_rules();
  return request;
}

// The red bytes of the pixels a triangle covers, with how many pixels have each.
std::map<int, std::size_t> covered_reds(const Frame& frame) {
  std::map<int, std::size_t> reds;
  for (std::size_t i = 0; i < frame.colour.size(); ++i) {
    if (frame.primitive[i] != Frame::no_primitive) ++reds[frame.colour[i].r];
  }
  return reds;
}

std::size_t pixels_differing(const Frame& a, const Frame& b) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < a.colour.size(); ++i) {
    const Rgba8 x = a.colour[i], y = b.colour[i];
    n += x.r != y.r || x.g != y.g || x.b != y.b || a.primitive[i] != b.primitive[i];
  }
  return n;
}

}  // namespace

TEST(RoundingTies, AFlatFaceIsOneColourEvenWhereItsLightSitsOnATie) {
  // GL_FLAT copies the provoking vertex's colour to every fragment: 0.1 x 255 = 25.5 in float,
  // a tie, which goes to the even 26 on every pixel. Interpolated through the perspective planes
  // instead, the 0.1 lands a float step either side at some pixels (25 there).
  ASSERT_EQ(0.1f * 255.0f, 25.5f);
  const int expected = gl_byte(0.1f);
  ASSERT_EQ(expected, 26);
  const Scene scene = angled_quad();
  RenderRequest request = gl_request(256, 256, Shading::flat);
  for (const char* pipeline : {"cpu-raster", "gl-shader", "gl-fixed"}) {
    const std::map<int, std::size_t> reds = covered_reds(render_with(pipeline, scene, request));
    ASSERT_EQ(reds.size(), 1u) << pipeline;
    EXPECT_EQ(reds.begin()->first, expected) << pipeline;
    EXPECT_GT(reds.begin()->second, 256u * 256u / 5) << pipeline;  // the quad fills a fifth
  }
  // The notes' flat rule lights the centroid: one colour a face all the same.
  request.rules.flat = FlatPoint::centroid;
  for (const char* pipeline : {"cpu-raster", "gl-shader"}) {
    const std::map<int, std::size_t> reds = covered_reds(render_with(pipeline, scene, request));
    ASSERT_EQ(reds.size(), 1u) << pipeline;
    EXPECT_EQ(reds.begin()->first, expected) << pipeline;
  }
}

TEST(RoundingTies, AConstantIsInterpolatedAsLlvmpipeInterpolatesItUnderGouraudAndPhong) {
  // Face on, the planes are flat and each pixel is interpolated_constant's value. Gouraud at
  // w = 1.1: the vertices' colour 0.1 comes out just under 0.1 (25.499998 x 255: 25), and both GL
  // pipelines must say so. Phong at w = 13: the base colour 1 comes out just under 1, lit by the
  // ambient 0.1 (25 again); divided by an interpolated weight of 1 (which lands on the same
  // float), it would be exactly 1 (26), as gl-shader once drew it.
  const float gouraud_colour = interpolated_constant(0.1f, 1.1f);
  const int gouraud_expected = gl_byte(gouraud_colour);
  const float phong_base = interpolated_constant(1.0f, 13.0f);
  const int phong_expected = gl_byte(phong_base * 0.1f);
  ASSERT_EQ(gouraud_expected, 25);  // the cases are ties that the interpolation breaks downwards
  ASSERT_EQ(phong_expected, 25);
  ASSERT_EQ(gl_byte(phong_base / interpolated_constant(1.0f, 13.0f) * 0.1f), 26);

  struct Case {
    Shading shading;
    float w;
    int expected;
    std::vector<const char*> pipelines;
  };
  for (const Case& c :
       {Case{Shading::gouraud, 1.1f, gouraud_expected, {"cpu-raster", "gl-shader", "gl-fixed"}},
        Case{Shading::phong, 13.0f, phong_expected, {"cpu-raster", "gl-shader"}}}) {
    Scene scene = face_on_scene(0.1f);
    Material white;
    white.diffuse = glm::vec3(1.0f);
    white.specular = glm::vec3(0.0f);
    scene.materials.push_back(white);
    // w = f - z with f = 1; the square spans 0.6 of the picture's height.
    add_square(scene, {0, 0}, 0.3f * c.w, 1.0f - c.w, 0, unit_uv);
    for (const char* pipeline : c.pipelines) {
      const std::map<int, std::size_t> reds =
          covered_reds(render_with(pipeline, scene, gl_request(64, 64, c.shading)));
      ASSERT_EQ(reds.size(), 1u) << pipeline << " at w = " << c.w;
      EXPECT_EQ(reds.begin()->first, c.expected) << pipeline << " at w = " << c.w;
      EXPECT_GT(reds.begin()->second, 64u * 64u / 4) << pipeline;
    }
  }
}

TEST(RoundingTies, GlsTwoPathsAndCpuRasterAgreeOnAConstantInterpolatedAtAnAngle) {
  // At an angle the planes are not flat, and the 0.1 comes out either side of itself: both
  // bytes of the tie appear. Fixed-function GL interpolates the colour as a varying; gl-shader
  // must do the same (not divide it by an interpolated 1, a step off at other pixels), and
  // cpu-raster follows llvmpipe's planes: the three agree at every pixel.
  const Scene scene = angled_quad();
  for (Shading shading : {Shading::gouraud, Shading::phong}) {
    const RenderRequest request = gl_request(256, 256, shading);
    const Frame cpu = render_with("cpu-raster", scene, request);
    std::map<int, std::size_t> reds = covered_reds(cpu);
    for (const auto& [red, pixels] : reds) EXPECT_TRUE(red == 25 || red == 26) << red;
    EXPECT_GT(reds[25], 100u) << "the tie is broken both ways";
    EXPECT_GT(reds[26], 100u) << "the tie is broken both ways";
    std::vector<const char*> others = {"gl-shader"};
    if (shading == Shading::gouraud) others.push_back("gl-fixed");
    for (const char* pipeline : others) {
      EXPECT_EQ(pixels_differing(cpu, render_with(pipeline, scene, request)), 0u)
          << pipeline << ", shading " << int(shading);
    }
  }
  // gl-fixed against gl-shader, GL's own two paths, directly.
  const RenderRequest gouraud = gl_request(256, 256, Shading::gouraud);
  EXPECT_EQ(pixels_differing(render_with("gl-fixed", scene, gouraud),
                             render_with("gl-shader", scene, gouraud)),
            0u);
}

TEST(RoundingTies, TexelsConvertAsGlConvertsANormalisedByte) {
  // 256 squares face on, each in its own material with a 1x1 texture of byte c (red c, green
  // 255 - c, blue 7c mod 256), flat shaded and lit by the ambient 0.1 alone, so each pixel is
  // the texel times 0.1 (GL_MODULATE). GL converts the byte as c x (1/255) (llvmpipe's unsigned
  // normalised fetch), which differs from c / 255 by a float step for 126 bytes; where the lit
  // value is a tie (c = 5, 15, 25, ...), the byte turns on it. Gouraud at w = 7, where the
  // interpolated 0.1 comes out exactly 0.1, must give the same bytes.
  const float w = 7.0f;
  ASSERT_EQ(interpolated_constant(0.1f, w), 0.1f);
  auto expected_byte = [](int c) { return gl_byte(float(c) * (1.0f / 255.0f) * 0.1f); };
  int turned = 0;  // bytes that c / 255 would turn the other way
  for (int c = 0; c < 256; ++c) turned += expected_byte(c) != gl_byte(float(c) / 255.0f * 0.1f);
  ASSERT_GT(turned, 0);

  Scene scene = face_on_scene(0.1f);
  auto texel_of = [](int c) {
    return Rgba8{std::uint8_t(c), std::uint8_t(255 - c), std::uint8_t(7 * c % 256), 255};
  };
  for (int c = 0; c < 256; ++c) {
    Image one(1, 1);
    one.at(0, 0) = texel_of(c);
    scene.textures.push_back({"byte " + std::to_string(c), one});
    Material m;
    m.diffuse = glm::vec3(1.0f);
    m.specular = glm::vec3(0.0f);
    m.diffuse_texture = c;
    scene.materials.push_back(m);
    // A 16 x 16 grid across 0.8 of the picture, a square a cell with a gap around it.
    const float pitch = 0.05f * w;
    add_square(scene, {(float(c % 16) - 7.5f) * pitch, (float(c / 16) - 7.5f) * pitch},
               0.35f * pitch, 1.0f - w, c, unit_uv);
  }
  for (Shading shading : {Shading::flat, Shading::gouraud}) {
    for (const char* pipeline : {"cpu-raster", "gl-shader", "gl-fixed"}) {
      const Frame frame = render_with(pipeline, scene, gl_request(192, 192, shading));
      std::size_t checked = 0, wrong = 0;
      std::set<int> seen;
      for (std::size_t i = 0; i < frame.colour.size(); ++i) {
        if (frame.primitive[i] == Frame::no_primitive) continue;
        const int c = int(frame.primitive[i] / 2);  // two triangles a square
        const Rgba8 t = texel_of(c), got = frame.colour[i];
        wrong += got.r != expected_byte(t.r) || got.g != expected_byte(t.g) ||
                 got.b != expected_byte(t.b);
        ++checked;
        seen.insert(c);
      }
      EXPECT_EQ(seen.size(), 256u) << pipeline;
      EXPECT_EQ(wrong, 0u) << pipeline << " (of " << checked << " pixels), shading "
                           << int(shading);
    }
  }
}

TEST(RoundingTies, TheNearestTexelIsTakenAtSTimesOneOverQ) {
  // GL looks a texture up at (s / q, t / q), q = 1 interpolated as s is; llvmpipe (fixed function
  // and textureProj alike) multiplies by 1 / q. Face on at w = 13, q comes out one float under 1
  // and 1 / q one float over: with s = the float under 1/4 at every corner of a 4-texel row,
  // s (1/q) reaches 1/4, texel 1, where s / q stays under it, texel 0.
  const float w = 13.0f;
  const float u = std::nextafter(0.25f, 0.0f);
  const float s = interpolated_constant(u, w), q = interpolated_constant(1.0f, w);
  const int texel = int(s * (1.0f / q) * 4.0f);
  ASSERT_EQ(texel, 1);
  ASSERT_EQ(int(s / q * 4.0f), 0);  // the division picks the other texel

  Scene scene = face_on_scene(1.0f);  // lit by the ambient 1: each pixel is its texel
  scene.lights[0].strength = 0.0f;
  Image row(4, 1);
  for (int x = 0; x < 4; ++x) row.at(x, 0) = {std::uint8_t(40 + 60 * x), 90, 200, 255};
  scene.textures.push_back({"row", row});
  Material m;
  m.diffuse = glm::vec3(1.0f);
  m.specular = glm::vec3(0.0f);
  m.diffuse_texture = 0;
  scene.materials.push_back(m);
  const glm::vec2 held(u, 0.5f);
  add_square(scene, {0, 0}, 0.3f * w, 1.0f - w, 0, {held, held, held, held});
  for (Shading shading : {Shading::flat, Shading::gouraud}) {
    for (const char* pipeline : {"cpu-raster", "gl-shader", "gl-fixed"}) {
      const std::map<int, std::size_t> reds =
          covered_reds(render_with(pipeline, scene, gl_request(64, 64, shading)));
      ASSERT_EQ(reds.size(), 1u) << pipeline;
      EXPECT_EQ(reds.begin()->first, row.at(texel, 0).r)
          << pipeline << ", shading " << int(shading);
    }
  }
}

namespace {

// model-view times a point as fixed-function GL computes it (Mesa's vertex program, and
// glLightfv for a light): x m0 + y m1 + z m2 + m3 column by column, each step rounded.
glm::vec3 times_model_view(const glm::mat4& m, glm::vec3 p) {
  glm::vec3 r;
  for (int i = 0; i < 3; ++i) {
    float sum = m[0][i] * p.x;
    sum = sum + m[1][i] * p.y;
    sum = sum + m[2][i] * p.z;
    r[i] = sum + m[3][i];
  }
  return r;
}

// GL 2.1's lighting of one vertex (2.14.1) with the ambient 0, Kd 1, Ks 0 and one white light:
// the red channel's byte, computed in the frame given (the eye's, or the world's, with the
// normal in that frame): att max(0, n . l) where att = 1 / (kc + kl d + kq d^2).
int lit_byte(glm::vec3 point, glm::vec3 normal, glm::vec3 light, glm::vec3 k) {
  const glm::vec3 to_light = light - point;
  const float d = std::sqrt(glm::dot(to_light, to_light));
  const glm::vec3 l = to_light * (1.0f / d);
  const glm::vec3 n = normal * (1.0f / std::sqrt(glm::dot(normal, normal)));
  const float att = 1.0f / (k.x + k.y * d + k.z * d * d);
  const float lit = std::max(glm::dot(n, l), 0.0f) * att;
  return gl_byte(std::min(lit, 1.0f));
}

}  // namespace

TEST(RoundingTies, FarFromTheOriginGlLightsInEyeCoordinatesAndSoDoesEveryPipelineUnderItsRules) {
  // A triangle 1e-3 across at (1000, 1000, -1000), the camera 3e-3 from it, a light 2e-3 from it,
  // flat shaded (GL_FLAT: one colour, its last vertex's). Fixed-function GL lights that vertex at
  // model-view times its position, in float: at 1e3 the product keeps about 6e-5 of each
  // coordinate, and the light's distance and angle come out a few percent off the world-space
  // ones, where the difference of two nearby floats is exact. The byte is worked out here both
  // ways; every pipeline under the `gl` rules must give the eye-space one.
  const glm::vec3 centre(1000.0f, 1000.0f, -1000.0f);
  Scene scene = face_on_scene(0.0f);
  scene.camera.position = centre + glm::vec3(0.0011f, 0.0007f, 0.003f);
  look_at(scene.camera, centre);
  scene.camera.focal_length = 0.001f;
  scene.camera.plane_height = 0.0006f;
  const glm::vec3 light_position = centre + glm::vec3(0.0004f, 0.0003f, 0.0006f);
  scene.lights[0] = {light_position, glm::vec3(1.0f), 1.0f, glm::vec3(1.0f, 0.0f, 1e6f)};
  Material white;
  white.diffuse = glm::vec3(1.0f);
  white.specular = glm::vec3(0.0f);
  scene.materials.push_back(white);
  Mesh& mesh = scene.meshes[0];
  mesh.positions = {centre + glm::vec3(-0.0005f, -0.0004f, 0.0f),
                    centre + glm::vec3(0.0005f, -0.0004f, 0.0001f),
                    centre + glm::vec3(0.0001f, 0.0006f, -0.0001f)};
  mesh.triangles = {{{Corner{0}, Corner{1}, Corner{2}}, 0}};

  const std::array<glm::vec3, 3>& p = {mesh.positions[0], mesh.positions[1], mesh.positions[2]};
  const glm::vec3 face = glm::cross(p[1] - p[0], p[2] - p[0]);  // made in world space
  const glm::mat4 view = world_to_camera_matrix(scene.camera);
  const glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(view)));
  const glm::vec3 k = scene.lights[0].attenuation;
  const int eye_byte = lit_byte(times_model_view(view, p[2]), normal_matrix * face,
                                times_model_view(view, light_position), k);
  const int world_byte = lit_byte(p[2], face, light_position, k);
  ASSERT_GE(std::abs(eye_byte - world_byte), 2) << eye_byte << " against " << world_byte;

  for (const char* pipeline : {"cpu-raster", "gl-shader", "gl-fixed"}) {
    const std::map<int, std::size_t> reds =
        covered_reds(render_with(pipeline, scene, gl_request(96, 96, Shading::flat)));
    ASSERT_EQ(reds.size(), 1u) << pipeline;
    EXPECT_EQ(reds.begin()->first, eye_byte) << pipeline << " (world space: " << world_byte << ")";
    EXPECT_GT(reds.begin()->second, 200u) << pipeline;
  }
  // The notes' transform lights in world space (notes 5), as the equation reads: the other byte.
  RenderRequest notes = gl_request(96, 96, Shading::flat);
  notes.rules.transform = Transform::notes;
  for (const char* pipeline : {"cpu-raster", "gl-shader"}) {
    const std::map<int, std::size_t> reds = covered_reds(render_with(pipeline, scene, notes));
    ASSERT_EQ(reds.size(), 1u) << pipeline;
    EXPECT_EQ(reds.begin()->first, world_byte) << pipeline << ", transform=notes";
  }
}

TEST(RoundingTies, AVertexColourIsSummedAsFixedFunctionGlSumsIt) {
  // Kd 0.8 under an ambient of 0.125 is exactly 0.1, and a light straight ahead adds a little:
  // attenuation 1 / 1.6e8 at any distance, so each vertex's diffuse is 6.25e-9. Fixed-function GL
  // sums the scene's colour and each light's Kd-weighted term, 0.8 x 0.125 + 6.25e-9 x (1 x 0.8),
  // and lands one float above 0.1; the notes' order, 0.8 x (0.125 + 6.25e-9), keeps exactly 0.1
  // (the term is under half a float of 0.125). Face on at w = 1.1, Gouraud, the interpolation
  // takes 0.1 just under the tie (25) and the float above it over (26).
  const float kd = 0.8f, ambient = 0.125f, w = 1.1f;
  const float diffuse = 1.0f / 1.6e8f;  // the attenuation, times n . l = 1
  const float gl_colour = kd * ambient + diffuse * (1.0f * kd);
  const float notes_colour = kd * (ambient + diffuse);
  const int gl_expected = gl_byte(interpolated_constant(gl_colour, w));
  ASSERT_EQ(notes_colour, 0.1f);
  ASSERT_GT(gl_colour, 0.1f);
  ASSERT_NE(gl_expected, gl_byte(interpolated_constant(notes_colour, w)));

  Scene scene = face_on_scene(ambient);
  scene.lights[0] = {{0.0f, 0.0f, 1e6f}, glm::vec3(1.0f), 1.0f, glm::vec3(1.6e8f, 0.0f, 0.0f)};
  Material grey;
  grey.diffuse = glm::vec3(kd);
  grey.specular = glm::vec3(0.0f);
  scene.materials.push_back(grey);
  add_square(scene, {0, 0}, 0.3f * w, 1.0f - w, 0, unit_uv);
  for (const char* pipeline : {"cpu-raster", "gl-shader", "gl-fixed"}) {
    const std::map<int, std::size_t> reds =
        covered_reds(render_with(pipeline, scene, gl_request(64, 64, Shading::gouraud)));
    ASSERT_EQ(reds.size(), 1u) << pipeline;
    EXPECT_EQ(reds.begin()->first, gl_expected) << pipeline;
  }
}
