// pipediff export: a scene as cpu-raster would draw it, as JSON that another renderer reads
// (docs/pipelines.md, "Drawing the same picture elsewhere").
#include <cstdio>
#include <memory>

#include "base/output_file.h"
#include "base/warnings.h"
#include "commands.h"
#include "session/export_scene.h"
#include "session/render_options.h"

namespace pipediff {

Command add_export_command(CLI::App& app) {
  CLI::App* command = app.add_subcommand(
      "export",
      "Write a scene as cpu-raster would draw it with these options, as JSON for another "
      "renderer: image, rules, camera and GL matrices, depth, lights, materials, models, ids");
  auto options = std::make_shared<RenderOptions>();
  // No --pipeline: the export describes cpu-raster's picture.
  add_render_options(*command, *options, false);
  auto output = std::make_shared<std::string>();
  command->add_option("-o,--output", *output, "JSON file to write, or - for stdout")->required();

  return {command, [options, output]() {
            check_render_options(*options);
            check_output_path(*output, "-o");
            const Scene scene = load_render_scene(*options);
            const PreparedSide side = prepare_side(*options, scene);
            const std::string text = export_scene_json(scene, side.request, options->scene);
            write_output_file(*output, text);
            if (!quiet() && !is_standard_output(*output)) {
              std::printf("wrote %s: %s, %s, %dx%d\n", output->c_str(), options->scene.c_str(),
                          shading_name(side.request.shading), side.request.width,
                          side.request.height);
            }
            return 0;
          }};
}

}  // namespace pipediff
