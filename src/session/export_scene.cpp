// Writing a scene and a request as the export another renderer reads.
#include "session/export_scene.h"

#include <cstdint>
#include <filesystem>
#include <map>
#include <string_view>
#include <system_error>

#include <nlohmann/json.hpp>

#include "image/colour.h"
#include "pipeline/capabilities.h"
#include "pipeline/clip_space.h"
#include "pipeline/depth_range.h"
#include "pipeline/rules.h"
#include "scene/camera.h"

namespace pipediff {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;  // the keys in the order docs/pipelines.md gives them

json vec3(glm::vec3 v) { return json::array({v.x, v.y, v.z}); }

// How many bytes from bytes[i] make one UTF-8 character (RFC 3629's table of well-formed
// sequences), or 0.
std::size_t utf8_length(std::string_view bytes, std::size_t i) {
  auto in = [&](std::size_t k, unsigned lo, unsigned hi) {
    return i + k < bytes.size() && (unsigned char)bytes[i + k] >= lo &&
           (unsigned char)bytes[i + k] <= hi;
  };
  const unsigned char b = bytes[i];
  if (b < 0x80) return 1;
  if (b >= 0xC2 && b <= 0xDF) return in(1, 0x80, 0xBF) ? 2 : 0;
  const unsigned lo = b == 0xE0 ? 0xA0 : b == 0xF0 ? 0x90 : 0x80;
  const unsigned hi = b == 0xED ? 0x9F : b == 0xF4 ? 0x8F : 0xBF;
  if (b >= 0xE0 && b <= 0xEF) return in(1, lo, hi) && in(2, 0x80, 0xBF) ? 3 : 0;
  if (b >= 0xF0 && b <= 0xF4)
    return in(1, lo, hi) && in(2, 0x80, 0xBF) && in(3, 0x80, 0xBF) ? 4 : 0;
  return 0;
}

// JSON holds Unicode text; OBJ and MTL names are bytes, now and then an old exporter's Latin-1.
// UTF-8 stays as it is; any other byte becomes the character of its number (U+0080 to U+00FF),
// which a reader can do to its own bytes to find a name.
json text(std::string_view bytes) {
  std::string out;
  for (std::size_t i = 0; i < bytes.size();) {
    const std::size_t length = utf8_length(bytes, i);
    if (length > 0) {
      out.append(bytes.substr(i, length));
      i += length;
      continue;
    }
    const unsigned char b = bytes[i++];
    out += char(0xC0 | (b >> 6));
    out += char(0x80 | (b & 0x3F));
  }
  return out;
}

// Column by column, as glUniformMatrix4fv takes a matrix with transpose GL_FALSE.
json column_major(const glm::mat4& m) {
  json out = json::array();
  for (int column = 0; column < 4; ++column)
    for (int row = 0; row < 4; ++row) out.push_back(m[column][row]);
  return out;
}

// A path another program can open from anywhere, or null when nothing is there to open.
json existing_file(const std::string& path) {
  std::error_code ec;
  if (path.empty() || !fs::is_regular_file(path, ec)) return nullptr;
  return text(fs::absolute(path, ec).lexically_normal().string());
}

json material_json(const Scene& scene, const Material& m) {
  return {{"name", text(m.name)},
          {"diffuse", vec3(m.diffuse)},
          {"specular", vec3(m.specular)},
          {"shininess", m.shininess},
          {"texture", m.diffuse_texture >= 0 ? existing_file(scene.textures[m.diffuse_texture].path)
                                             : json(nullptr)},
          {"clamp", m.clamp_texture}};
}

json rules_json(const PipelineRules& rules) {
  json values = json::object();
  for (const RuleDescriptor& rule : rule_descriptors())
    values[std::string(rule.name)] = std::string(rule.labels[rule.get(rules)]);
  return {{"spec", rule_spec(rules)}, {"values", values}};
}

// The terms of notes 5's equation that the rules pick, named for what they compute.
json lighting_json(const PipelineRules& r) {
  const bool gl_colour = r.colour_out == ColourOut::clamp_round_even;
  return {
      {"specular", r.specular == Specular::half_vector ? "half-vector" : "reflected-ray"},
      {"falloff", r.falloff == Falloff::gl_attenuation ? "attenuation" : "inverse-square"},
      {"ambient", r.ambient == Ambient::add ? "add" : "floor"},
      {"flat", r.flat == FlatPoint::provoking_vertex ? "provoking-vertex" : "centroid"},
      {"clamp", gl_colour ? "per-vertex" : "per-pixel"},
      {"to_bytes", gl_colour ? "round-half-even" : "truncate"},
      {"interpolation", r.interpolation == Interpolation::perspective ? "perspective" : "affine"},
      {"space", r.transform == Transform::matrix ? "eye" : "world"},
  };
}

// A model's usemtl names and the materials (indices into "materials") its faces got by them;
// a name not listed gets the default material.
json material_names(const Scene& scene, const Mesh& mesh) {
  std::map<std::string, int> by_name;
  for (const Triangle& t : mesh.triangles)
    if (t.material >= 0) by_name[scene.materials[t.material].name] = t.material;
  json out = json::object();
  for (const auto& [name, index] : by_name) out[text(name).get<std::string>()] = index;
  return out;
}

// load_render_scene draws every vertex as a point when a scene has nothing else to draw.
bool every_vertex_a_point(const Mesh& mesh) {
  if (!mesh.triangles.empty() || !mesh.lines.empty() || mesh.points.size() != mesh.positions.size())
    return false;
  for (std::size_t i = 0; i < mesh.points.size(); ++i)
    if (mesh.points[i] != int(i)) return false;
  return true;
}

json range(std::uint64_t first, std::size_t count) {
  return {{"first_id", first}, {"count", count}};
}

json models_json(const Scene& scene) {
  std::uint64_t next_triangle = 0, next_other = 0;
  for (const Instance& instance : scene.instances)
    next_other += scene.meshes[instance.mesh].triangles.size();
  json models = json::array();
  for (const Instance& instance : scene.instances) {
    const Mesh& mesh = scene.meshes[instance.mesh];
    json model = {
        {"mesh", instance.mesh}, {"name", text(mesh.name)}, {"file", existing_file(mesh.name)}};
    if (model["file"].is_null()) {
      model["no_file"] = "made by pipediff in memory, not read from a file: nothing to open";
    }
    model["model_to_world"] = column_major(instance.model_to_world);
    model["vertices"] = mesh.positions.size();
    model["vertex_colours"] = !mesh.colours.empty();
    model["materials"] = material_names(scene, mesh);
    model["triangles"] = range(next_triangle, mesh.triangles.size());
    next_triangle += mesh.triangles.size();
    // Lines and points after every triangle, instance by instance (primitive_ids.h).
    model["lines"] = range(next_other, mesh.lines.size());
    next_other += mesh.lines.size();
    model["points"] = range(next_other, mesh.points.size());
    next_other += mesh.points.size();
    model["every_vertex_a_point"] = every_vertex_a_point(mesh);
    models.push_back(model);
  }
  return models;
}

json primitive_ids_json(std::uint64_t count) {
  return {
      {"order",
       "the triangles of every entry of \"models\" in turn (a file placed twice is numbered "
       "twice), each in its OBJ's order; then, entry by entry, its line segments (an `l` of n "
       "vertices is n - 1 segments) and then its points (`p`, one per index)"},
      {"triangulation",
       "a face of n corners gives n - 2 triangles in the order made: a convex face (no corner "
       "turning clockwise once the face is projected on the coordinate plane its Newell normal "
       "points most along, x before y before z, turned over where that normal points down the "
       "axis) as the fan (0, i, i + 1) from its first corner; a concave one by ear clipping: "
       "cut the first corner, from the start, that turns anticlockwise and whose triangle holds "
       "no other corner (its edges included), start again, and fan what is left from its first "
       "corner once three are left or no ear is found (docs/pipelines.md)"},
      {"count", count},
      {"image",
       {{"format", "RGBA PNG, 8 bits a channel, the size of the picture"},
        {"origin", "top-left"},
        {"encoding", "id = R + 256 * G + 65536 * B, alpha 255"},
        {"background", json::array({255, 255, 255})},
        {"id_limit", 0xFFFFFF}}}};
}

}  // namespace

std::string export_scene_json(const Scene& scene, const RenderRequest& request,
                              const std::string& scene_name) {
  const Camera& c = scene.camera;
  const ClipMapping clip = clip_mapping(scene, request.width, request.height);
  const DepthRange depth = scene_depth_range(scene);
  const Rgba8 background = to_rgba8_truncate(scene.settings.background);  // as cpu-raster fills
  json lights = json::array();
  for (const Light& light : scene.lights) {
    lights.push_back({{"position", vec3(light.position)},
                      {"colour", vec3(light.colour)},
                      {"strength", light.strength},
                      {"attenuation", vec3(light.attenuation)}});
  }
  json materials = json::array();
  for (const Material& material : scene.materials)
    materials.push_back(material_json(scene, material));
  std::uint64_t primitives = 0;
  for (const Instance& instance : scene.instances) {
    const Mesh& mesh = scene.meshes[instance.mesh];
    primitives += mesh.triangles.size() + mesh.lines.size() + mesh.points.size();
  }

  const json j = {
      {"format", export_format},
      {"scene", text(scene_name)},
      {"width", request.width},
      {"height", request.height},
      {"viewport", json::array({0, 0, request.width, request.height})},
      {"background", vec3(scene.settings.background)},
      {"background_rgba8", json::array({background.r, background.g, background.b, 255})},
      {"shading", shading_name(request.shading)},
      {"wireframe", request.wireframe},
      {"point_size", point_pixels(request)},
      {"rules", rules_json(request.rules)},
      {"camera",
       {{"position", vec3(c.position)},
        {"orientation",
         json::array({vec3(c.orientation[0]), vec3(c.orientation[1]), vec3(c.orientation[2])})},
        {"focal_length", c.focal_length},
        {"plane_height", c.plane_height},
        {"world_to_view", column_major(world_to_camera_matrix(c))},  // notes 2.4
        {"projection", column_major(projection_matrix(clip))},       // notes 3.4 as GL_PROJECTION
        // Multiplied in float as both GL pipelines do: clip = world_to_clip * world to the bit.
        {"world_to_clip", column_major(model_view_projection(scene, clip))}}},
      {"depth",
       {{"near_distance", depth.near_distance},
        {"far_distance", depth.far_distance},
        {"clip_z", json::array({clip.depth_a, clip.depth_b})},
        {"test", "greater"},
        {"clear", 0.0},
        {"bits", 24}}},
      {"ambient", scene.settings.ambient},
      {"lights", lights},
      {"lighting", lighting_json(request.rules)},
      {"materials", materials},
      {"default_material", material_json(scene, default_material())},
      {"models", models_json(scene)},
      {"primitive_ids", primitive_ids_json(primitives)},
  };
  return j.dump(2) + "\n";
}

}  // namespace pipediff
