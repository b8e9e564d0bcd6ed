// notes 5.5 and 5.6: lighting at the vertices or at each point, shared by cpu-raster and cpu-ray.
#include "shading/surface_shading.h"

#include <algorithm>
#include <cstddef>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "pipeline/eye_space.h"
#include "scene/normals.h"

namespace pipediff {

WorldMesh to_world(const Mesh& mesh, const glm::mat4& model_to_world, bool need_normals) {
  WorldMesh world;
  world.positions.reserve(mesh.positions.size());
  for (glm::vec3 p : mesh.positions)
    world.positions.push_back(glm::vec3(model_to_world * glm::vec4(p, 1.0f)));
  if (!need_normals) return world;
  // Normals transform by the inverse transpose, so non-uniform scales keep them perpendicular.
  const glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(model_to_world)));
  for (glm::vec3 n : mesh.normals) world.normals.push_back(normal_matrix * n);
  world.mean_normals = mean_vertex_normals(world.positions, mesh.triangles);
  if (!mesh.triangles.empty()) {
    world.one_material = mesh.triangles[0].material;
    for (const Triangle& t : mesh.triangles) {
      if (t.material != *world.one_material) {
        world.one_material.reset();
        break;
      }
    }
  }
  return world;
}

namespace {

// What a corner (or a flat face) lit at `point` carries to the rasteriser: its light, or, where
// its colours are clamped at the vertices (colour=round-even), those colours as fixed-function GL
// makes them (summed as GL sums them where the ambient is added too, gl_vertex_colours), clamped.
LightTerms carried_light(const LightingModel& lighting, bool clamped, glm::vec3 point,
                         glm::vec3 normal, const Material& material, glm::vec3 base) {
  if (clamped && lighting.ambient_rule == Ambient::add) {
    const VertexColours c =
        gl_vertex_colours(lighting, point, normal, material.shininess, base, material.specular);
    return {glm::clamp(c.primary, 0.0f, 1.0f), glm::clamp(c.secondary, 0.0f, 1.0f)};
  }
  const LightTerms light = light_point(lighting, point, normal, material.shininess);
  if (!clamped) return light;
  return {glm::clamp(base * light.diffuse, 0.0f, 1.0f),
          glm::clamp(material.specular * light.specular, 0.0f, 1.0f)};
}

bool clamped_at_vertices(const PipelineRules& rules, Shading shading) {
  return shading != Shading::phong && rules.colour_out == ColourOut::clamp_round_even;
}

// A world point or normal where it is lit: as it is, or in eye coordinates.
glm::vec3 lit_point(const EyeSpace* eye, glm::vec3 world) {
  return eye ? eye->point(world) : world;
}
glm::vec3 lit_normal(const EyeSpace* eye, glm::vec3 world) {
  return eye ? eye->normal(world) : world;
}

}  // namespace

void light_positions(const Scene& scene, const LightingModel& lighting, const PipelineRules& rules,
                     const Mesh& mesh, const WorldMesh& world, std::size_t first, std::size_t last,
                     LightTerms* lit, const EyeSpace* eye) {
  const Material& material = material_of(scene, world.one_material.value());
  const bool clamped = clamped_at_vertices(rules, Shading::gouraud);
  for (std::size_t p = first; p < last; ++p) {
    lit[p] = carried_light(lighting, clamped, lit_point(eye, world.positions[p]),
                           lit_normal(eye, world.mean_normals[p]), material,
                           corner_base(material, mesh, Corner{int(p)}));
  }
}

ShadedTriangle shade_triangle(const Scene& scene, const LightingModel& lighting,
                              const PipelineRules& rules, Shading shading, const Mesh& mesh,
                              const WorldMesh& world, const Triangle& triangle,
                              const LightTerms* lit_positions, const EyeSpace* eye) {
  const Material& material = material_of(scene, triangle.material);
  const bool clamp_vertices = clamped_at_vertices(rules, shading);
  // Phong lights the corners' interpolated point and normal, so they travel in the space it lights
  // in; flat and Gouraud shading carry their world ones (taken to eye coordinates only where lit).
  const bool per_pixel = shading == Shading::phong;
  ShadedTriangle out;
  for (int k = 0; k < 3; ++k) {
    const Corner& corner = triangle.corners[k];
    out.positions[k] = world.positions[corner.position];
    Varyings& v = out.corners[k];
    v.world = per_pixel ? lit_point(eye, out.positions[k]) : out.positions[k];
    v.uv = corner.uv >= 0 ? mesh.uvs[corner.uv] : glm::vec2(0.0f);
    v.base = corner_base(material, mesh, corner);
  }
  const auto& positions = out.positions;
  const glm::vec3 world_face = face_normal(positions[0], positions[1], positions[2]);
  if (shading == Shading::flat) {
    // Flat: one lighting of the face with the face normal and one base colour, at its
    // centroid (the mean of the corners' colours) or, as GL_FLAT, at its last vertex (that
    // vertex's colour: GL takes every flat value from the provoking vertex).
    const bool centroid = rules.flat == FlatPoint::centroid;
    const glm::vec3 world_centroid = (positions[0] + positions[1] + positions[2]) / 3.0f;
    const glm::vec3 point = lit_point(eye, centroid ? world_centroid : positions[2]);
    const glm::vec3 base =
        centroid ? face_mean_base(material, mesh, triangle) : out.corners[2].base;
    const LightTerms light =
        carried_light(lighting, clamp_vertices, point, lit_normal(eye, world_face), material, base);
    for (Varyings& v : out.corners) {
      v.base = base;
      v.diffuse_light = light.diffuse;
      v.specular_light = light.specular;
    }
  } else {
    for (int k = 0; k < 3; ++k) {
      const Corner& corner = triangle.corners[k];
      const bool mean_normal = corner.normal < 0;
      const glm::vec3 world_normal =
          mean_normal ? world.mean_normals[corner.position] : world.normals[corner.normal];
      const bool voted = glm::dot(world_normal, world_normal) != 0.0f;
      // A position no face voted for a normal takes the face's.
      if (per_pixel) {
        out.corners[k].normal = lit_normal(eye, voted ? world_normal : world_face);
        continue;
      }
      out.corners[k].normal = voted ? world_normal : world_face;
      // notes 5.5 (Gouraud): light the vertices; the rakes interpolate the light.
      if (lit_positions && mean_normal && voted) {
        out.corners[k].diffuse_light = lit_positions[corner.position].diffuse;
        out.corners[k].specular_light = lit_positions[corner.position].specular;
        continue;
      }
      const LightTerms light = carried_light(lighting, clamp_vertices, lit_point(eye, positions[k]),
                                             lit_normal(eye, voted ? world_normal : world_face),
                                             material, out.corners[k].base);
      out.corners[k].diffuse_light = light.diffuse;
      out.corners[k].specular_light = light.specular;
    }
  }

  out.surface = {&material, shading == Shading::phong, clamp_vertices, shading == Shading::flat};
  return out;
}

// for_each_component visits the fields in declaration order, and Varyings holds floats only:
// a field's components are the bits from its offset in floats.
static_assert(sizeof(Varyings) == varying_components * sizeof(float));
template <class Field>
constexpr std::uint32_t bits_at(std::size_t offset) {
  constexpr std::uint32_t count = sizeof(Field) / sizeof(float);
  return ((1u << count) - 1) << (offset / sizeof(float));
}

std::uint32_t shaded_components(const Surface& surface) {
  std::uint32_t used = bits_at<float>(offsetof(Varyings, inverse_depth)) |
                       bits_at<float>(offsetof(Varyings, one_over_w));
  if (surface.material->diffuse_texture >= 0) used |= bits_at<glm::vec2>(offsetof(Varyings, uv));
  if (surface.lit_per_pixel) {
    used |= bits_at<glm::vec3>(offsetof(Varyings, world)) |
            bits_at<glm::vec3>(offsetof(Varyings, normal)) |
            bits_at<glm::vec3>(offsetof(Varyings, base));
  } else if (!surface.flat) {  // a flat surface's base and light are the face's, not planes
    used |= bits_at<glm::vec3>(offsetof(Varyings, diffuse_light)) |
            bits_at<glm::vec3>(offsetof(Varyings, specular_light));
    if (!surface.clamped_at_vertices) used |= bits_at<glm::vec3>(offsetof(Varyings, base));
  }
  return used;
}

void shade_points(const Scene& scene, const LightingModel& lighting, const PipelineRules& rules,
                  const Surface& surface, const Varyings* points, int count, glm::vec3* colours) {
  if (!surface.lit_per_pixel) {
    for (int k = 0; k < count; ++k)
      colours[k] = shade_point(scene, lighting, rules, surface, points[k]);
    return;
  }
  // notes 5.6, as shade_point lights a point. Lanes past `count` repeat the last point: every lane
  // is computed, and a real point keeps the unused ones finite.
  const Material& material = *surface.material;
  LaneVec3 positions, normals;
  for (int k = 0; k < Lanes::count; ++k) {
    const Varyings& v = points[std::min(k, count - 1)];
    positions.set(k, v.world);
    normals.set(k, v.normal);
  }
  const LaneLightTerms light = light_points(lighting, positions, normals, material.shininess);
  for (int k = 0; k < count; ++k) {
    const Varyings& v = points[k];
    const glm::vec3 texel = surface_texel(scene, rules, material, v);
    colours[k] = surface_colour({light.diffuse.at(k), light.specular.at(k)}, v.base * texel,
                                material.specular);
  }
}

}  // namespace pipediff
