// PixelTrace: how one pixel of a frame got its colour, for the window's pixel inspector. Where the
// sample lay in the primitive that won the pixel, the attributes interpolated there, the lighting
// terms and the rules that acted, and every fragment that reached the pixel. Plain data: a
// pipeline that can trace fills it (Renderer::trace_pixel), the window shows it.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "image/colour.h"
#include "pipeline/frame.h"
#include "pipeline/rules.h"

namespace pipediff {

// One fragment that reached the pixel, in the order the depth test saw them (scene order).
struct TracedFragment {
  std::uint32_t primitive = Frame::no_primitive;
  float depth = 0.0f;              // as the depth store keeps it (Frame::depth's sense)
  bool passed_depth_test = false;  // nearer than every fragment before it: it wrote the pixel
};

// One light's share of the light at a point (notes 5.1 to 5.3), before ambient.
struct TracedLight {
  int light = 0;                 // index into the scene's lights
  float distance = 0.0f;         // d, from the point to the light
  float visibility = 1.0f;       // shadows (cpu-ray): how much of the light arrives, 0 to 1
  float falloff = 0.0f;          // proximity P (5.1) times visibility
  float incidence = 0.0f;        // D = max(0, N.L) (5.2)
  float specular_factor = 0.0f;  // max(0, R.V)^n or N.H^n (5.3), by the specular rule
  glm::vec3 diffuse{0.0f};       // colour * P * D: this light's diffuse light
  glm::vec3 specular{0.0f};      // colour * P * specular_factor: its specular light
};

// The attributes at the sample after the perspective divide (notes 3.3.1), as the fragment stage
// shaded them.
struct TracedAttributes {
  float inverse_depth = 0.0f;  // 1/|z| (notes 3.4.1), or GL's window z under depth=window-z24
  glm::vec3 world{0.0f};       // the point lit (Phong): eye coordinates under transform=matrix
  glm::vec3 normal{0.0f};      // the normal lit (Phong), not yet unit length
  glm::vec2 uv{0.0f};
  glm::vec3 base{1.0f};           // Kd times the vertex colour
  glm::vec3 diffuse_light{0.0f};  // flat and Gouraud: the light worked out at the vertices
  glm::vec3 specular_light{0.0f};
  float one_over_w = 1.0f;  // 1/w (perspective), 1 (affine): what they were divided by
};

struct PixelTrace {
  // What won the pixel: nothing (the background), a filled triangle, a triangle's edge
  // (wireframe), or an OBJ line or point.
  enum class Kind : std::uint8_t { none, triangle, edge, line, point };

  int x = 0, y = 0;                               // the pixel, rows from the top
  std::uint32_t primitive = Frame::no_primitive;  // the winner's scene-wide index (Frame)
  Kind kind = Kind::none;

  // Where, in pixel space (y down, integer coordinates at pixel centres).
  std::array<glm::vec2, 3> corners{};  // the corners drawn: a triangle's after the near clip (which
  int corner_count = 0;                // may cut it into several), a line's two, a point's one
  glm::vec2 sample{0.0f};  // where the attributes were taken: the pixel centre under GL's
                           // coverage and lines, the rake's or the line's step under the notes'
                           // (notes 3.2, 3.3: near the pixel, not at its centre), a point's vertex
  glm::vec3 barycentric{0.0f};  // three corners: their weights at the sample (summing to 1)

  TracedAttributes attributes;

  // Shading (notes 5).
  std::string material;              // the material's name
  bool lit_per_pixel = false;        // Phong: lit here, `lights` filled; else lit at the vertices
  bool clamped_at_vertices = false;  // colour=round-even, flat or Gouraud: the vertices carry
                                     // clamp(base * light) and clamp(Ks * specular) (GL)
  bool textured = false;
  glm::vec3 texel{1.0f};                  // the texture's colour at uv (1 when untextured)
  glm::vec3 specular_colour{0.0f};        // Ks
  float shininess = 0.0f;                 // n of notes 5.3
  std::vector<TracedLight> lights;        // Phong: each light at the sample; empty otherwise
  float ambient = 0.0f;                   // the scene's ambient level a (notes 5.4)
  Ambient ambient_rule = Ambient::floor;  // floor: diffuse raised to at least a; add: a added
  glm::vec3 diffuse_light{0.0f};   // the light that met the colours: Phong's (lights summed, then
  glm::vec3 specular_light{0.0f};  // ambient), or the attributes' interpolated from the vertices
  glm::vec3 colour{0.0f};  // base * texel * diffuse + Ks * specular (clamped at the vertices:
                           // texel * diffuse + specular), before 8 bits

  // What the frame holds at the pixel, bit for bit.
  Rgba8 rgba{};        // colour in 8 bits by the colour rule, or the background
  float depth = 0.0f;  // as Frame::depth stores it

  std::vector<std::string> rules;       // "rule=value" for each rule that acted on the pixel
  std::vector<TracedFragment> history;  // every fragment at the pixel; empty for the background
};

}  // namespace pipediff
