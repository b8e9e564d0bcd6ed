// Reading the export's JSON with nlohmann_json; every problem becomes one Failure.
#include "export_file.h"

#include <nlohmann/json.hpp>

#include "failure.h"
#include "text.h"

namespace gl33 {
namespace {

using json = nlohmann::json;

// Keys looked up with the file named in every message.
class Reader {
 public:
  explicit Reader(std::string path) : path_(std::move(path)) {}

  [[noreturn]] void fail(const std::string& what) const { throw Failure(path_ + ": " + what); }

  const json& at(const json& object, const char* key) const {
    if (!object.is_object() || !object.contains(key)) fail(std::string("no '") + key + "'");
    return object[key];
  }

  // The value at `key` when `fits` says it is of the kind named by `kind`.
  template <class Fits>
  const json& of_kind(const json& object, const char* key, Fits fits, const char* kind) const {
    const json& j = at(object, key);
    if (!fits(j)) fail(std::string("'") + key + "' is not " + kind);
    return j;
  }

  float number(const json& object, const char* key) const {
    return of_kind(
               object, key, [](const json& j) { return j.is_number(); }, "a number")
        .get<float>();
  }

  std::uint32_t count(const json& object, const char* key) const {
    auto fits = [](const json& j) {
      return j.is_number_unsigned() && j.get<std::uint64_t>() <= 0xFFFFFFFFu;
    };
    return of_kind(object, key, fits, "a count").get<std::uint32_t>();
  }

  std::string text(const json& object, const char* key) const {
    return of_kind(
               object, key, [](const json& j) { return j.is_string(); }, "a string")
        .get<std::string>();
  }

  bool flag(const json& object, const char* key) const {
    return of_kind(
               object, key, [](const json& j) { return j.is_boolean(); }, "true or false")
        .get<bool>();
  }

  glm::vec3 vec3(const json& object, const char* key) const {
    const json& j = at(object, key);
    if (!j.is_array() || j.size() != 3 || !j[0].is_number() || !j[1].is_number() ||
        !j[2].is_number()) {
      fail(std::string("'") + key + "' is not three numbers");
    }
    return {j[0].get<float>(), j[1].get<float>(), j[2].get<float>()};
  }

  // Sixteen numbers, column by column.
  glm::mat4 matrix(const json& object, const char* key) const {
    const json& j = at(object, key);
    if (!j.is_array() || j.size() != 16) fail(std::string("'") + key + "' is not 16 numbers");
    glm::mat4 m(1.0f);
    for (int i = 0; i < 16; ++i) {
      if (!j[i].is_number()) fail(std::string("'") + key + "' is not 16 numbers");
      m[i / 4][i % 4] = j[i].get<float>();
    }
    return m;
  }

  std::optional<std::string> path_or_null(const json& object, const char* key) const {
    const json& j = at(object, key);
    if (j.is_null()) return std::nullopt;
    return text(object, key);
  }

 private:
  std::string path_;
};

Material read_material(const Reader& read, const json& j) {
  return {read.text(j, "name"),        read.vec3(j, "diffuse"),         read.vec3(j, "specular"),
          read.number(j, "shininess"), read.path_or_null(j, "texture"), read.flag(j, "clamp")};
}

// The rules as a GL renderer can follow them; those GL decides for itself are read for what
// they are (the caller may say that it drew GL's).
Lighting read_lighting(const Reader& read, const json& values) {
  auto is = [&](const char* rule, const char* value) { return read.text(values, rule) == value; };
  Lighting l;
  l.half_vector = is("specular", "half-vector");
  l.attenuation = is("falloff", "gl");
  l.ambient_added = is("ambient", "add");
  l.flat_at_vertex = is("flat", "provoking-vertex");
  l.clamp_per_vertex = is("colour", "round-even");
  l.perspective = is("interpolation", "perspective");
  l.eye_space = is("transform", "matrix");
  l.cull_back = is("faces", "cull-back");
  l.cull_near = is("near", "cull");
  l.texture = is("texture", "nearest")      ? TextureLookup::notes_nearest
              : is("texture", "gl-nearest") ? TextureLookup::gl_nearest
                                            : TextureLookup::gl_bilinear;
  return l;
}

Model read_model(const Reader& read, const json& j) {
  Model m;
  m.file = read.path_or_null(j, "file");
  m.name = read.text(j, "name");
  m.model_to_world = read.matrix(j, "model_to_world");
  m.vertices = read.count(j, "vertices");
  const json& names = read.at(j, "materials");
  if (!names.is_object()) read.fail("a model's 'materials' is not an object");
  for (const auto& [name, index] : names.items()) {
    if (!index.is_number_unsigned()) read.fail("material '" + name + "' has no index");
    m.materials[name] = index.get<int>();
  }
  const json &triangles = read.at(j, "triangles"), &lines = read.at(j, "lines"),
             &points = read.at(j, "points");
  m.first_triangle = read.count(triangles, "first_id");
  m.triangle_count = read.count(triangles, "count");
  m.first_line = read.count(lines, "first_id");
  m.line_count = read.count(lines, "count");
  m.first_point = read.count(points, "first_id");
  m.point_count = read.count(points, "count");
  m.every_vertex_a_point = read.flag(j, "every_vertex_a_point");
  return m;
}

}  // namespace

Export read_export(const std::string& path) {
  const std::string text = read_file(path);
  const Reader read(path);
  json j;
  try {
    // An export nests a few levels deep: a file nested far deeper is refused as it is read, not
    // walked later by recursive code until the stack runs out.
    constexpr int max_depth = 64;
    j = json::parse(text, [&](int depth, json::parse_event_t, json&) {
      if (depth > max_depth) read.fail("nested deeper than 64 levels: not a pipediff export");
      return true;
    });
  } catch (const json::exception& e) {
    read.fail(std::string("not JSON: ") + e.what());
  }
  if (!j.is_object() || !j.contains("format") || j["format"] != "pipediff-export 1") {
    read.fail("not a pipediff export (its \"format\" is not \"pipediff-export 1\")");
  }

  Export e;
  e.width = int(read.count(j, "width"));
  e.height = int(read.count(j, "height"));
  if (e.width < 1 || e.height < 1 || e.width > 16384 || e.height > 16384) {
    read.fail("the picture's size is out of range");
  }
  const json& background = read.at(j, "background_rgba8");
  if (!background.is_array() || background.size() != 4) read.fail("bad 'background_rgba8'");
  for (int i = 0; i < 4; ++i) e.background[i] = background[i].get<std::uint8_t>();
  const std::string shading = read.text(j, "shading");
  e.shading = shading == "flat"      ? Shading::flat
              : shading == "gouraud" ? Shading::gouraud
              : shading == "phong"   ? Shading::phong
                                     : (read.fail("unknown shading '" + shading + "'"), Shading{});
  e.wireframe = read.flag(j, "wireframe");
  e.point_size = int(read.count(j, "point_size"));
  if (e.point_size < 1 || e.point_size > 64) read.fail("'point_size' is out of range");
  const json& rules = read.at(j, "rules");
  e.rules = read.text(rules, "spec");
  const json& values = read.at(rules, "values");
  e.lighting = read_lighting(read, values);
  const char* gl_decides[][2] = {{"coverage", "pixel-centre"},
                                 {"depth", "window-z24"},
                                 {"lines", "gl"},
                                 {"transform", "matrix"}};
  for (const auto& [rule, gl] : gl_decides) {
    const std::string value = read.text(values, rule);
    if (value != gl) e.drawn_as_gl.push_back(std::string(rule) + "=" + value);
  }

  const json& camera = read.at(j, "camera");
  e.eye = read.vec3(camera, "position");
  const json& orientation = read.at(camera, "orientation");
  if (!orientation.is_array() || orientation.size() != 3) read.fail("bad camera 'orientation'");
  e.forward = {orientation[2][0].get<float>(), orientation[2][1].get<float>(),
               orientation[2][2].get<float>()};
  e.world_to_view = read.matrix(camera, "world_to_view");
  e.world_to_clip = read.matrix(camera, "world_to_clip");

  e.ambient = read.number(j, "ambient");
  for (const json& l : read.at(j, "lights")) {
    e.lights.push_back({read.vec3(l, "position"), read.vec3(l, "colour"),
                        read.number(l, "strength"), read.vec3(l, "attenuation")});
  }
  for (const json& m : read.at(j, "materials")) e.materials.push_back(read_material(read, m));
  e.default_material = read_material(read, read.at(j, "default_material"));
  for (const json& m : read.at(j, "models")) e.models.push_back(read_model(read, m));
  for (const Model& m : e.models) {
    for (const auto& [name, index] : m.materials) {
      if (index >= int(e.materials.size())) read.fail("material '" + name + "' is not listed");
    }
  }
  e.primitive_count = read.count(read.at(j, "primitive_ids"), "count");
  return e;
}

}  // namespace gl33
