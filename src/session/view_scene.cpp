// Writing the window's view as a scene file.
#include "session/view_scene.h"

#include <filesystem>

#include <nlohmann/json.hpp>

#include "base/error.h"
#include "base/input_file.h"
#include "base/json_input.h"
#include "pipeline/capabilities.h"
#include "scene/scene_file.h"

namespace pipediff {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

json vec(glm::vec3 v) { return json::array({v.x, v.y, v.z}); }

// The models of the scene file, each file made absolute so the new file may live anywhere.
json models_of(const std::string& scene_spec) {
  const std::string file = scene_spec_file(scene_spec);
  if (fs::path(file).extension() == ".obj") {
    return json::array({{{"file", fs::absolute(file).lexically_normal().string()}}});
  }
  // Loaded once already: it reads and parses.
  json models = parse_json(read_input_file(file, "a scene file"), file).at("models");
  const fs::path base = fs::absolute(file).parent_path();
  for (json& model : models) {
    model["file"] = (base / model["file"].get<std::string>()).lexically_normal().string();
  }
  return models;
}

}  // namespace

std::string scene_json_for_view(const std::string& scene_spec, const Scene& scene,
                                const RenderRequest& request) {
  const Camera& c = scene.camera;
  json lights = json::array();
  for (const Light& light : scene.lights) {
    lights.push_back({{"position", vec(light.position)},
                      {"colour", vec(light.colour)},
                      {"strength", light.strength},
                      {"attenuation", vec(light.attenuation)}});
  }
  const json j = {
      {"description", "A view of " + scene_spec + " saved by pipediff-view."},
      {"models", models_of(scene_spec)},
      // The orientation as it is, [r, u, f] (notes 2.2), so the camera comes back bit for bit.
      {"camera",
       {{"position", vec(c.position)},
        {"orientation",
         json::array({vec(c.orientation[0]), vec(c.orientation[1]), vec(c.orientation[2])})},
        {"focal_length", c.focal_length},
        {"plane_height", c.plane_height}}},
      {"lights", lights},
      {"shading", shading_name(request.shading)},
      {"ambient", scene.settings.ambient},
      {"background", vec(scene.settings.background)},
      {"width", request.width},
      {"height", request.height},
  };
  return j.dump(2) + "\n";
}

}  // namespace pipediff
