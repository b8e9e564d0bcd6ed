// pipediff render: one scene through one pipeline to a PNG.
#include <chrono>
#include <cstdio>
#include <memory>

#include "base/output_file.h"
#include "commands.h"
#include "session/render_options.h"

namespace pipediff {

Command add_render_command(CLI::App& app) {
  CLI::App* command = app.add_subcommand("render", "Render a scene through one pipeline to a PNG");
  auto options = std::make_shared<RenderOptions>();
  add_render_options(*command, *options);
  auto output = std::make_shared<std::string>();
  command->add_option("-o,--output", *output, "PNG file to write")->required();

  return {command, [options, output]() {
            const auto started = std::chrono::steady_clock::now();
            check_render_options(*options);
            check_output_path(*output, "-o");
            const Scene scene = load_render_scene(*options);
            const PreparedSide side = prepare_side(*options, scene);
            Renderers renderers;
            const Frame frame = render_side(renderers, side, scene, options->verbose);
            const double ms = std::chrono::duration<double, std::milli>(
                                  std::chrono::steady_clock::now() - started)
                                  .count();
            save_png(*output, frame.image());
            std::printf("wrote %s: %s, %s, %s, %dx%d in %.0f ms\n", output->c_str(),
                        options->scene.c_str(), options->pipeline.c_str(),
                        shading_name(side.request.shading), frame.width, frame.height, ms);
            return 0;
          }};
}

}  // namespace pipediff
