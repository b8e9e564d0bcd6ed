// Scene files (JSON), built-in scenes and bare models.
#include "scene/scene_file.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>

#include "base/error.h"
#include "base/input_file.h"
#include "base/json_input.h"
#include "image/ppm.h"
#include "scene/camera.h"
#include "scene/obj_loader.h"
#include "scene/scene_info.h"

namespace pipediff {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr float pi = 3.14159265358979f;
constexpr float degrees = pi / 180.0f;
// Vertical field of view of a fitted camera.
constexpr float fitted_half_angle = 20.0f * degrees;

// Reads JSON values, turning every type or range problem into an InputError naming the file.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& what) const { throw InputError(file_, 0, what); }

  float number(const json& j, const std::string& key) const {
    if (!j.is_number()) fail("'" + key + "' must be a number");
    const float v = j.get<float>();
    if (!std::isfinite(v)) fail("'" + key + "' must be finite");
    return v;
  }

  long long integer(const json& j, const std::string& key) const {
    if (!j.is_number_integer()) fail("'" + key + "' must be a whole number");
    if (j.is_number_unsigned() && j.get<unsigned long long>() > (1ull << 62)) {
      fail("'" + key + "' is out of range");
    }
    return j.get<long long>();
  }

  glm::vec3 vec3(const json& j, const std::string& key) const {
    if (!j.is_array() || j.size() != 3) fail("'" + key + "' must be an array of three numbers");
    return {number(j[0], key), number(j[1], key), number(j[2], key)};
  }

  std::string string(const json& j, const std::string& key) const {
    if (!j.is_string()) fail("'" + key + "' must be a string");
    return j.get<std::string>();
  }

  // Unknown keys are most often typos: say so rather than ignore them silently.
  void expect_keys(const json& object, std::string_view where) const {
    if (!object.is_object()) fail("'" + std::string(where) + "' must be an object");
    const auto& table = scene_file_keys();
    const auto place = std::find_if(table.begin(), table.end(),
                                    [&](const SceneFileKeys& k) { return k.where == where; });
    for (const auto& [key, value] : object.items()) {
      if (std::find(place->keys.begin(), place->keys.end(), key) == place->keys.end()) {
        warn(file_ + ": unknown key '" + key + "' in " + std::string(where) + " (ignored)");
      }
    }
  }

 private:
  std::string file_;
};

// notes 1.1.1: scale, then rotate about x, y and z (notes 2.1), then translate.
glm::mat4 model_transform(const json& model, const Reader& read) {
  glm::mat4 translate(1.0f), rotate(1.0f), scale(1.0f);
  if (model.contains("translate")) {
    translate = glm::translate(glm::mat4(1.0f), read.vec3(model["translate"], "translate"));
  }
  if (model.contains("rotate")) {
    const glm::vec3 r = read.vec3(model["rotate"], "rotate") * degrees;
    rotate = glm::mat4(rotation_z(r.z) * rotation_y(r.y) * rotation_x(r.x));
  }
  if (model.contains("scale")) {
    const json& s = model["scale"];
    if (!s.is_number() && !(s.is_array() && s.size() == 3))
      read.fail("'scale' must be a number or an array of three numbers");
    const glm::vec3 factors =
        s.is_number() ? glm::vec3(read.number(s, "scale")) : read.vec3(s, "scale");
    if (factors.x == 0 || factors.y == 0 || factors.z == 0) read.fail("'scale' must not be zero");
    scale = glm::scale(glm::mat4(1.0f), factors);
  }
  return translate * rotate * scale;
}

void read_camera(const json& j, Scene& scene, const Reader& read) {
  read.expect_keys(j, "camera");
  Camera& camera = scene.camera;
  if (j.contains("position")) camera.position = read.vec3(j["position"], "camera.position");
  if (j.contains("look_at") && j.contains("orientation")) {
    read.fail("camera: give 'look_at' or 'orientation', not both");
  }
  if (j.contains("look_at")) {
    const glm::vec3 target = read.vec3(j["look_at"], "camera.look_at");
    if (glm::length(target - camera.position) < 1e-6f)
      read.fail("camera.look_at equals camera.position");
    look_at(camera, target);
  } else if (j.contains("orientation")) {
    const json& o = j["orientation"];
    if (!o.is_array() || o.size() != 3)
      read.fail("camera.orientation must be [r, u, f], three vectors");
    const glm::vec3 r = read.vec3(o[0], "camera.orientation"),
                    u = read.vec3(o[1], "camera.orientation"),
                    f = read.vec3(o[2], "camera.orientation");
    // notes 2.2: unit vectors at right angles with f = r x u; anything else skews or mirrors
    // the picture (or, degenerate, draws nothing).
    constexpr float tolerance = 1e-3f;
    const auto unit = [&](glm::vec3 v) { return std::abs(glm::length(v) - 1.0f) < tolerance; };
    if (!unit(r) || !unit(u) || !unit(f) || std::abs(glm::dot(r, u)) > tolerance ||
        std::abs(glm::dot(r, f)) > tolerance || std::abs(glm::dot(u, f)) > tolerance ||
        glm::dot(glm::cross(r, u), f) < 0.0f) {
      read.fail(
          "camera.orientation [r, u, f] must be unit vectors at right angles with f = r x u "
          "(notes 2.2); or give 'look_at'");
    }
    camera.orientation = glm::mat3(r, u, f);
  }
  if (j.contains("focal_length"))
    camera.focal_length = read.number(j["focal_length"], "focal_length");
  if (j.contains("plane_height"))
    camera.plane_height = read.number(j["plane_height"], "plane_height");
  if (!(camera.focal_length > 0)) read.fail("camera.focal_length must be positive");
  if (!(camera.plane_height > 0)) read.fail("camera.plane_height must be positive");
}

void read_lights(const json& j, Scene& scene, const Reader& read) {
  if (!j.is_array()) read.fail("'lights' must be an array");
  for (const json& l : j) {
    read.expect_keys(l, "lights[]");
    Light light;
    if (!l.contains("position")) read.fail("every light needs a 'position'");
    light.position = read.vec3(l["position"], "light.position");
    if (l.contains("colour")) light.colour = read.vec3(l["colour"], "light.colour");
    if (l.contains("strength")) light.strength = read.number(l["strength"], "light.strength");
    if (light.strength < 0) read.fail("light.strength must not be negative");
    light.attenuation = gl_attenuation_for(light.strength);
    if (l.contains("attenuation")) {
      light.attenuation = read.vec3(l["attenuation"], "light.attenuation");
      const glm::vec3 k = light.attenuation;
      if (k.x < 0 || k.y < 0 || k.z < 0 || k.x + k.y + k.z <= 0) {
        read.fail("light.attenuation [kc, kl, kq] must be non-negative and not all zero");
      }
    }
    scene.lights.push_back(light);
  }
}

Shading parse_shading(const std::string& name, const Reader& read) {
  Shading shading;
  if (!shading_named(name, shading)) read.fail(unknown_shading(name));
  return shading;
}

}  // namespace

Scene load_scene_text(std::string_view text, const std::string& path) {
  const Reader read(path);
  const json j = parse_json(text, path);
  read.expect_keys(j, "the scene");

  Scene scene;
  const fs::path base = fs::path(path).parent_path();
  if (!j.contains("models") || !j["models"].is_array() || j["models"].empty()) {
    read.fail("'models' must be a non-empty array of {\"file\": ...}");
  }
  std::map<std::string, int> loaded;  // a file placed twice is one mesh, instanced twice
  for (const json& model : j["models"]) {
    read.expect_keys(model, "models[]");
    if (!model.contains("file")) read.fail("every model needs a 'file'");
    const std::string file = (base / read.string(model["file"], "file")).string();
    const auto found = loaded.find(file);
    const int mesh = found != loaded.end() ? found->second : loaded[file] = load_obj(file, scene);
    scene.instances.push_back({mesh, model_transform(model, read)});
  }

  RenderSettings& settings = scene.settings;
  if (j.contains("shading"))
    settings.shading = parse_shading(read.string(j["shading"], "shading"), read);
  if (j.contains("ambient")) settings.ambient = read.number(j["ambient"], "ambient");
  if (j.contains("background")) settings.background = read.vec3(j["background"], "background");
  if (j.contains("point_size")) {
    const long long size = read.integer(j["point_size"], "point_size");
    if (size < 1 || size > max_point_size)
      read.fail("'point_size' must be 1 to " + std::to_string(max_point_size) + " pixels");
    settings.point_size = int(size);
  }
  const long long width = j.contains("width") ? read.integer(j["width"], "width") : settings.width;
  const long long height =
      j.contains("height") ? read.integer(j["height"], "height") : settings.height;
  check_image_size(width, height, path);
  settings.width = int(width);
  settings.height = int(height);

  if (j.contains("camera")) {
    read_camera(j["camera"], scene, read);
  } else {
    fit_camera_to_bounds(scene);
  }
  if (j.contains("lights")) {
    read_lights(j["lights"], scene, read);
  } else {
    add_default_light(scene);
  }
  return scene;
}

namespace {

Scene load_scene_file(const std::string& path) {
  return load_scene_text(read_input_file(path, "a scene file"), path);
}

Scene load_bare_model(const std::string& path) {
  Scene scene;
  scene.instances.push_back({load_obj(path, scene), glm::mat4(1.0f)});
  fit_camera_to_bounds(scene);
  add_default_light(scene);
  return scene;
}

bool ends_with(const std::string& s, const std::string& suffix) {
  if (s.size() < suffix.size()) return false;
  return std::equal(suffix.rbegin(), suffix.rend(), s.rbegin(),
                    [](char a, char b) { return std::tolower(a) == std::tolower(b); });
}

}  // namespace

std::string scenes_dir() {
  if (const char* dir = std::getenv("PIPEDIFF_SCENES_DIR"); dir && *dir) return dir;
  return PIPEDIFF_SCENES_DIR;
}

std::vector<std::string> builtin_scene_names() {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(scenes_dir(), ec)) {
    if (entry.path().extension() == ".json") names.push_back(entry.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::string scene_spec_file(const std::string& spec) {
  if (ends_with(spec, ".obj") || ends_with(spec, ".json")) return spec;
  const fs::path builtin = fs::path(scenes_dir()) / (spec + ".json");
  std::error_code ec;
  if (spec.find('/') == std::string::npos && fs::is_regular_file(builtin, ec)) {
    return builtin.string();
  }
  std::string names;
  for (const auto& name : builtin_scene_names()) names += (names.empty() ? "" : ", ") + name;
  throw InputError(
      spec, 0,
      "not a scene: give a built-in name (" + names + "), a .json scene file or an .obj model");
}

Scene load_scene(const std::string& spec) {
  const std::string file = scene_spec_file(spec);
  return ends_with(file, ".obj") ? load_bare_model(file) : load_scene_file(file);
}

namespace {

// Where a fitted camera looks from: the front (+z), a little above and to the right, unless the
// model shows little of itself that way (under a quarter of the area it shows along its best
// axis: a flat model seen edge on). Then from the axis it shows most of itself along, on the side
// most of that area faces (its front faces); a flat model face on.
glm::vec3 fitted_view_direction(const Scene& scene) {
  glm::vec3 shown(0.0f), facing(0.0f);  // twice the projected areas, and their signed sums
  for (const Instance& instance : scene.instances) {
    const Mesh& mesh = scene.meshes[instance.mesh];
    auto world = [&](int position) {
      return glm::vec3(instance.model_to_world * glm::vec4(mesh.positions[position], 1.0f));
    };
    for (const Triangle& t : mesh.triangles) {
      const glm::vec3 a = world(t.corners[0].position), b = world(t.corners[1].position),
                      c = world(t.corners[2].position);
      const glm::vec3 n = glm::cross(b - a, c - a);
      if (!std::isfinite(n.x) || !std::isfinite(n.y) || !std::isfinite(n.z)) continue;
      shown += glm::abs(n);
      facing += n;
    }
  }
  const float most = std::max({shown.x, shown.y, shown.z});
  if (!(most > 0.0f) || shown.z >= 0.25f * most) return glm::normalize(glm::vec3(0.4f, 0.3f, 1.0f));
  const int axis = shown.x >= shown.y ? 0 : 1;
  const float side = facing[axis] < 0.0f ? -1.0f : 1.0f;
  const float other = axis == 0 ? shown.y : shown.x;
  const bool flat = other < 1e-3f * most && shown.z < 1e-3f * most;
  glm::vec3 direction = flat ? glm::vec3(0.0f) : glm::vec3(0.4f, 0.3f, 0.3f);
  direction[axis] = side;
  return glm::normalize(direction);
}

}  // namespace

void fit_camera_to_bounds(Scene& scene) {
  const Bounds bounds = scene_stats(scene).bounds;
  const glm::vec3 centre = bounds.empty ? glm::vec3(0.0f) : bounds.centre();
  const float radius =
      std::max(bounds.empty ? 1.0f : glm::length(bounds.max - bounds.min) * 0.5f, 1e-4f);

  // notes 3.4 puts the centre of projection f behind the camera's position; place that centre
  // where the bounding sphere just fits the vertical field of view, with 5% to spare.
  Camera& camera = scene.camera;
  camera.focal_length = 0.5f * radius;
  camera.plane_height = 2.0f * camera.focal_length * std::tan(fitted_half_angle);
  const glm::vec3 direction = fitted_view_direction(scene);
  const float eye_distance = 1.05f * radius / std::sin(fitted_half_angle);
  camera.position = centre + direction * (eye_distance - camera.focal_length);
  look_at(camera, centre);
}

void add_default_light(Scene& scene) {
  const Bounds bounds = scene_stats(scene).bounds;
  const glm::vec3 centre = bounds.empty ? glm::vec3(0.0f) : bounds.centre();
  const Camera& camera = scene.camera;
  const glm::vec3 up = camera.orientation[1];
  const float distance = glm::length(camera.position - centre);
  Light light;
  light.position = camera.position + up * (0.5f * distance);
  const float d = glm::length(light.position - centre);
  light.strength = 4.0f * pi * d * d;  // notes 5.1: S / (4 pi d^2) = 1 at the centre
  light.attenuation = gl_attenuation_for(light.strength);
  scene.lights.push_back(light);
}

namespace {

std::string size_out_of_range(const std::string& size) {
  return "image size " + size + " is out of range: each side 1 to " +
         std::to_string(max_image_side) + ", at most 64 Mi pixels";
}

bool size_in_range(long long width, long long height) {
  return width >= 1 && height >= 1 && width <= max_image_side && height <= max_image_side &&
         width * height <= max_image_pixels;
}

}  // namespace

void check_image_size(long long width, long long height, const std::string& where) {
  if (!size_in_range(width, height)) {
    throw InputError(where, 0,
                     size_out_of_range(std::to_string(width) + "x" + std::to_string(height)));
  }
}

std::string image_size_problem(std::string_view text, ImageSize& size) {
  const auto x = text.find('x');
  const char* begin = text.data();
  const char* end = begin + text.size();
  long long w = 0, h = 0;
  const auto [w_end, w_error] =
      std::from_chars(begin, x == std::string_view::npos ? end : begin + x, w);
  const auto [h_end, h_error] = x == std::string_view::npos
                                    ? std::from_chars_result{}
                                    : std::from_chars(begin + x + 1, end, h);
  // "64x", "x64" and "64x64junk": not a size; a side too large to read: a size out of range.
  if (x == std::string_view::npos || w_end != begin + x || h_end != end ||
      w_error == std::errc::invalid_argument || h_error == std::errc::invalid_argument) {
    return "'" + std::string(text) + "' is not WIDTHxHEIGHT, for example 640x480";
  }
  if (w_error != std::errc() || h_error != std::errc() || !size_in_range(w, h))
    return size_out_of_range(std::string(text));
  size = {int(w), int(h)};
  return "";
}

ImageSize parse_image_size(std::string_view text, const std::string& where) {
  ImageSize size;
  if (const std::string problem = image_size_problem(text, size); !problem.empty())
    throw InputError(where, 0, problem);
  return size;
}

const std::vector<SceneFileKeys>& scene_file_keys() {
  static const std::vector<SceneFileKeys> keys = {
      {"the scene",
       {"description", "models", "camera", "lights", "shading", "ambient", "background", "width",
        "height", "point_size"}},
      {"models[]", {"file", "scale", "rotate", "translate"}},
      {"camera", {"position", "look_at", "orientation", "focal_length", "plane_height"}},
      {"lights[]", {"position", "colour", "strength", "attenuation"}},
  };
  return keys;
}

}  // namespace pipediff
