// pipediff info: what a model or scene holds, as text or JSON.
#include <cstdio>
#include <memory>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "scene/scene_file.h"
#include "scene/scene_info.h"

namespace pipediff {

Command add_info_command(CLI::App& app) {
  CLI::App* command = app.add_subcommand("info",
                                         "Count the vertices, triangles, materials and "
                                         "textures of a model or scene, with its bounds");
  auto path = std::make_shared<std::string>();
  auto as_json = std::make_shared<bool>(false);
  command->add_option("model", *path, "model .obj, scene .json or built-in scene name")->required();
  command->add_flag("--json", *as_json, "print JSON");

  return {command, [path, as_json]() {
            const Scene scene = load_scene(*path);
            const SceneStats s = scene_stats(scene);
            const glm::vec3 lo = s.bounds.min, hi = s.bounds.max;
            if (*as_json) {
              const nlohmann::json out = {
                  {"file", *path},
                  {"vertices", s.vertices},
                  {"triangles", s.triangles},
                  {"lines", s.lines},
                  {"points", s.points},
                  {"materials", s.materials},
                  {"textures", s.textures},
                  {"bounds", {{"min", {lo.x, lo.y, lo.z}}, {"max", {hi.x, hi.y, hi.z}}}},
              };
              std::printf("%s\n", out.dump(2).c_str());
            } else {
              std::printf(
                  "%s\n  vertices   %zu\n  triangles  %zu\n  lines      %zu\n"
                  "  points     %zu\n  materials  %zu\n  textures   %zu\n"
                  "  bounds     (%g, %g, %g) to (%g, %g, %g)\n",
                  path->c_str(), s.vertices, s.triangles, s.lines, s.points, s.materials,
                  s.textures, lo.x, lo.y, lo.z, hi.x, hi.y, hi.z);
            }
            return 0;
          }};
}

}  // namespace pipediff
