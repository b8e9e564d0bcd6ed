// Writing a sweep case as a scene file (case_scene.h).
#include "sweep/case_scene.h"

#include <filesystem>

#include <nlohmann/json.hpp>

#include "base/error.h"
#include "base/input_file.h"
#include "base/json_input.h"
#include "base/output_file.h"
#include "scene/scene_file.h"

namespace pipediff {
namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

namespace {

json vec3(glm::vec3 v) { return json::array({v.x, v.y, v.z}); }

// A model file as the case's scene names it.
std::string model_path(const fs::path& file, const fs::path& scene_folder,
                       const fs::path& relative_root) {
  const fs::path absolute = fs::absolute(file).lexically_normal();
  const fs::path inside = absolute.lexically_relative(relative_root);
  if (!inside.empty() && *inside.begin() != "..") {
    return absolute.lexically_relative(scene_folder).generic_string();
  }
  return absolute.generic_string();
}

}  // namespace

std::string case_scene_json(const std::string& model_spec, const SweepCase& c,
                            const std::string& scene_path, const std::string& relative_root,
                            const std::string& description) {
  const fs::path scene_folder = fs::absolute(scene_path).parent_path().lexically_normal();
  const fs::path root = fs::absolute(relative_root).lexically_normal();
  const fs::path source = scene_spec_file(model_spec);
  json scene;
  scene["description"] = description;
  scene["models"] = json::array();
  if (source.extension() == ".json") {
    // The models of the model's own scene file, their paths made to work from the case's.
    const json original =
        parse_json(read_input_file(source.string(), "a scene file"), source.string());
    if (!original.contains("models")) {
      throw InputError(source.string(), 0, "cannot read its models again");
    }
    for (json model : original["models"]) {
      const fs::path file = source.parent_path() / model["file"].get<std::string>();
      model["file"] = model_path(file, scene_folder, root);
      scene["models"].push_back(model);
    }
    if (original.contains("background")) scene["background"] = original["background"];
  } else {
    scene["models"].push_back({{"file", model_path(source, scene_folder, root)}});
  }
  scene["camera"] = {{"position", vec3(c.position)},
                     {"look_at", vec3(c.look_at)},
                     {"focal_length", c.focal_length},
                     {"plane_height", c.plane_height}};
  scene["lights"] = json::array();
  for (const Light& light : c.lights) {
    scene["lights"].push_back({{"position", vec3(light.position)},
                               {"colour", vec3(light.colour)},
                               {"strength", light.strength}});
  }
  scene["shading"] = shading_name(c.shading);
  scene["ambient"] = c.ambient;
  scene["width"] = c.width;
  scene["height"] = c.height;
  return scene.dump(2) + "\n";
}

std::string case_diff_command(const SweepCase& c, const std::string& scene_path,
                              const std::string& out) {
  return "pipediff diff --scene " + scene_path + " --a cpu-raster --b " + c.pipeline + " --rules " +
         case_rules(c) + " --out " + out;
}

}  // namespace pipediff
